using System;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Properties.Regression;

/// <summary>
/// Random worlds that once broke an invariant, replayed from their CsCheck seeds (each comment says what it found and
/// what fixed it). A seed names a world through <see cref="WorldGen"/>: when the generator changes, these keep running
/// as fresh random worlds, and the failing worlds they found live on as the scenario tests in <c>Reliability/</c>.
/// </summary>
public class SeedRegressionTests
{
    [TestCase("79QOZ0JSqPh2", Description = "A planar cylinder created deep inside a box: the expanding polytope's normal pointed off the plane (NaN motion); now the in-plane directional push.")]
    [TestCase("0bvMYjJhUKt2", Description = "A body wedged between a wall and a slope while squashing on the floor was pushed from one pending surface into the other (0.4 m); now the minimal push. Also a straight slide whose axis swung as it stopped (a stall).")]
    [TestCase("e9I4umkiZXm1", Description = "A take-off from a ceiling at zero normal speed ended its lift at once; the growing stretch re-touched the ceiling at the same instant for ever (the body never caught up).")]
    [TestCase("9L7zgVe8BKP2", Description = "A box created in a gap smaller than itself at 1 km (wedged: exempt until clear); the rest of the world must keep every invariant.")]
    [TestCase("a83L50iBYIJ2", Description = "A box falling from a ceiling take-off: its lift held it below its ballistic path (energy read low, then 'rose'); and a body squashed in a slot narrower than its squashed width (squeezed: exempt).")]
    [TestCase("7LC-BfgReY22", Description = "A ball pushed along a hull's contact plane (out of a pending surface) past the face's edge came to rest 1.1 cm off the hull; a collision now ends in a fall when its support is out of reach.")]
    [TestCase("6b7_-gMqTdR2", Description = "A small box sliding up a steep slope at 100 km: un-stretching as it slowed widened it across the slope and raised its centre (the energy slack of a slide).")]
    [TestCase("5Vey4TEwAxI2", Description = "A stretched sphere sliding to a stop on a floor rounds up and its centre rises: the slide's low energy is not a reference for the rest after it.")]
    [TestCase("7YXPhch7rFx2", Description = "As above, at 159 m, the slide ending in free flight.")]
    [TestCase("4eQl6GjhwZ71", Description = "A slide stopping after gravity was turned upwards divided 0 by 0 (NaN centre); the slide now leaves a surface gravity pulls it off.")]
    [TestCase("0000c3-Xy093", Description = "A gravity of 3e-37 along a ceiling hid it from the clearance test (0 / 3e-37 for the linear root): the body flew through.")]
    [TestCase("e9UJtQYIa0d2", Description = "A body touching a wall at zero normal speed, restitution 0: its stretch grew into the wall as it fell alongside, touched at the same instant for ever; walls are now left at least at the bounce floor.")]
    [TestCase("aGKWbi8Ole91", Description = "Soak, planar: gravity of 1e-30 (its square underflows in float) made the free motion bound's jump time 0 / 0: every search stalled and two bodies lagged for ever; the bound works in double and follows the velocity where gravity has no direction.")]
    [TestCase("5Trzy5o2lW92", Description = "Soak, planar: a body sliding down a wedge into the floor rested on the floor in the pose turned for the wedge, 8.5 mm inside it; a crease rest handed to the other surface now stands on it.")]
    [TestCase("apCyYAD9ufe1", Description = "Soak, planar: a ball squashing against one box's corner with another box's corner queued, the two corner planes facing almost head-on: the push out of the queued plane ran 7 m across the primary in a frame and left the ball 9 cm inside the box's top face; such a plane is replaced by the collider itself.")]
    [TestCase("1_pjKHKwB8Q2", Description = "Soak, 860 m out: after gravity was turned to (0.25, 7.55, 6.26) a cylinder slid along a wall-ceiling crease and, un-stretching as it slowed, widened 7.9 mm into the ceiling; a crease slide now moves the centre across the crease by the change of the body's extent toward the second surface.")]
    [TestCase("6VnZvnZ6_Nq2", Description = "Soak, planar: a stretched cylinder created inside a thin slab that overlaps a second box was pushed out of the slab into the box and back for every pass, and collided inside both, 0.49 m deep for 0.1 s; a placement whose pushes do not settle now takes the shortest push along one direction that clears every collider.")]
    [TestCase("7JD2ghZqdtj2", Description = "Soak, planar: a 0.38 m ball created across a 3.5 cm wall, beside a hull, was pushed between the colliders it overlapped without settling and collided inside a box, 0.54 m deep; fixed with the clearing push of 6VnZvnZ6_Nq2.")]
    [TestCase("e4Nw_LgJQ1y2", Description = "Soak, 9.6 km out: a thin cylinder standing in a floor corner between two box walls woke when gravity turned to +x; its axis turned at once onto the fall line, 0.25 m into the wall behind it, and the collision left that wall through the other wall's face: it escaped the container. The turn at a mode change is now cut back to what keeps the body out, the axis held and the turn retried on the grid.")]
    [TestCase("egqoUYypPDV2", Description = "Found while replaying issue 9's seeds: a squashing cylinder set moving sideways at 1 m/s (a steep path started at its apex) holds its axis along the velocity for 1 ms, then snaps upright, stretched, 6.5 cm into the floor; the free search skipped its horizon probe on a motion bound that does not cover the snap. Now it probes wherever the axis may be held.")]
    [TestCase("8fz9JVaaxYt1", Description = "Soak (issue 9): reported as a body in a collision 2.6 cm inside a static box (planar, two boxes and a hull); it does not replay on 223dc2e or 5aa5341, with 1 or 2 workers, Debug or Release. Kept as a guard.")]
    [TestCase("0yMj39v3_sK1", Description = "Soak, planar: a cylinder slides down one of two identical floor wedges 1.4 um apart (coplanar faces within round-off); each slide hits the other wedge's face at zero normal speed and hands the body over at the same instant, over and over, until the budget runs out: it lags for ever (the cause is the slide's search, CartoonWorld.Slide.cs). Fixed: a slide skips a still collider lying wholly under its support plane (the next tile), as it skips the support.")]
    [TestCase("aYz7P7_Brhh1", Description = "Soak, planar, found after the axis-turn fix (it fails the same with the turn check off): a 1.6 x 0.7 cm box created still in a closed box with hulls on the floor still lags behind world time when the run ends (CatchesUp). Fixed by the same rule as 0yMj39v3_sK1 (a slide skips a still collider wholly under its support plane).")]
    [TestCase("4X4Lysm0e2k2", Description = "Soak (240 s, this session), 1 km out: a cylinder that slid into a floor-wall crease is handed wall slide, crease rest, wake, zero-speed wall impact at one instant, then stays in that collision with the floor queued, 1.7 mm inside the floor for seconds (also on 5aa5341). Keeps every invariant since the axis-turn fix (the turn at a change of mode is cut back to what keeps the body out).")]
    [TestCase("4j7nvfmmbhP2", Description = "Soak, planar: a cylinder created inside a thin hull, under a box closer than its width, collides on the hull's top vertex at zero speed with the box's corner queued; the collision turned it up into the box and the push out of the corner's plane ran metres along the slot each frame, leaving it 0.2-0.3 m in the box off the hull. The collision's turn is now cut back where it would stand the body up across a slot (Reliability/SlotTests).")]
    [TestCase("8LTFYQwvwwj1", Description = "Soak, planar: a hull body squashing on the floor between a wall and a low ramp's tip (both queued) was held by the tip's upright plane while pushed out of the wall, and ended 0.54 m inside the wall; a clear corner/edge/tip plane no longer bounds the first push, the ramp itself bounds a second (Reliability/SlotTests).")]
    [TestCase("awRufm1byCy1", Description = "Soak, planar: a rigid cylinder pushed out of a box into a 0.635 m slot meets the box at zero speed; its 1.2 s collision turned it from upright to lying (0.68 m across) and it pressed 4.3 cm into the wall. The turn is cut back to what keeps it out; a body then carried along a box corner's plane, off the box, is no longer held by that plane (Reliability/SlotTests).")]
    [TestCase("7MjSs9nrur-1", Description = "Soak, planar, open container: a body in a collision 5.2 mm inside the top of a box at t = 1.42 s (not traced); keeps every invariant since the slot-turn and pending-push changes of 4j7nvfmmbhP2 / 8LTFYQwvwwj1 / awRufm1byCy1.")]
    [TestCase("c5vsWXpXAdZ1", Description = "Soak (200 s, 2 workers, this session), planar: a fast cylinder (12.7 m/s) in a collision 0.16 m inside a floor wedge at the run's end (t = 3.78 s); not traced. It keeps every invariant since the merges of 2026-12-23 (slot turn, pending hand-off, squash slowed with its turn), not traced which.")]
    [TestCase("cJfSHb9kDxs2", Description = "Soak (200 s, 2 workers, this session), planar, 10 km out: a body (a 0.41 m cylinder among three hulls) still lags behind world time after the run (CatchesUp); not traced. It keeps every invariant since the merges of 2026-12-23 (slot turn, pending hand-off, squash slowed with its turn), not traced which.")]
    [TestCase("duugWRrmy3D1", Description = "Soak (180 s, 2 workers), planar: a diamond hull body created over a hull, moving along its velocity near the apex of a steep path (0.39 m/s across, 0.14 m/s up), was pushed out of colliders in that pose, but flies leaning onto the full window's lean from its first instant (65 degrees further) and collided 3.7 cm inside the hull (reported at 0.15 s, once it left the squeezed exemption). The push now clears the pose the flight starts in (Reliability/SteepStartTests). The SetStyle call of the report restyles another body.")]
    [TestCase("addFTQKUBsb2", Description = "Soak (180 s, 2 workers), planar: a nearly inelastic never-rest cylinder thrown up under a double-pyramid hull slid 0.21 m up its side with gravity off and flew off 0.83 m of energy height above what it had: the planar face test took the side (an edge between two faces tilted out of the plane) for an edge, so the level rule did not act. A side is now a face when a face with that in-plane normal crosses the plane through the contact (Reliability/PlanarHullSideTests).")]
    [TestCase("5G-iwaYdbgw1", Description = "Soak (240 s, 1 worker), planar, 767 m out, tilted gravity: a rigid box resting on a hull's side woke and re-rested at one instant 3,297 times (t = 0.2502 s) and lagged for ever (CatchesUp). Keeps every invariant since the planar side rule of addFTQKUBsb2 (fails with it reverted); the wake itself not traced.")]
    [TestCase("6wqJFTfa2u51", Description = "Soak (240 s, 1 worker), planar: a thin cylinder squashing end-on against a 2 cm wide double-pyramid hull's side was measured 0.27 mm inside it at its maximum squash while 3e-5 m clear: the side is an edge between two faces tilted 0.57 degrees out of the plane, within the face-snap angle, and the distance was taken along the tilted face normal, where the cylinder's depth counts. A snap that reads less than GJK's distance is refused (Reliability/PlanarHullSideTests). The SetVelocity/SetPosition calls of the report do not matter (the same with the body alone).")]
    [TestCase("0000c3-Xy1bA", Description = "Once a body sliding into a floor-wall crease, handed between the two at one instant until its budget ran out (fixed: it slides along the crease; CreaseTests). Since wall hits keep their height: a cylinder with s_min = 1 settling on the floor in a corner of three walls stood up onto the downhill line in one float step at the end of its 1.4 s collision (a stretch half of no time kept its whole turn), 0.42 m into a wall the pending search never found; each half's turn is now no faster than the body moves (Reliability/UnsquashableTurnTests).")]
    [TestCase("4imIa5FCwLw1", Description = "Soak, planar: a cylinder landing at 6.2 m/s between the left wall and two floor wedges side by side (upright faces 0.657 m from the wall) squashes to s = 0.31, 0.98 m across; at 0.667 s it is 0.1174 m in the wall and 3.7 mm from the taller wedge's face: 0.771 m wide in the slot. A squeezed slot (it does not fit); the harness now counts a body whose push out of one surface would close the gap to the facing one (Reliability/SqueezedSlotTests).")]
    [TestCase("6oGxcIQ2ES52", Description = "Soak (180 s, seeds9old at 22e5312), planar, closed 4 m box: a body squashing on the floor between the left wall and a hull (queued as a corner's plane) was lifted 0.264 m out of that wedge by the pending pushes and came to rest in the air (RestSupported); the end of a collision now checks that a half-space primary is still touched, as for a box or hull.")]
    [TestCase("2oj7jDO2dx-1", Description = "Soak (240 s), planar: a closed 3.8 m box with four hulls; a box body (s_min 0.098) created at (-0.25, 0.20) moving at 5.7 m/s. Fixed: its squash slowed with its turn (TurningSquashTests) and its centre carried out of the room by the push out of two facing walls (SqueezedRoomTests). Open: at 2.17 s, squashing on the floor, it is pushed over hull 5 apex 0.40 m into the slope its queued plane does not stand for (NoPenetration). Keeps every invariant since slow contacts squash as deep as their approach (not proven that this later defect is fixed).")]
    [TestCase("43JNV6QhZW-2", Description = "Soak (180 s, 1 worker, main b762212), planar, closed 3.7 m box whose floor is removed at step 40 (the body goes on against its plane): a 0.39 m cylinder in a collision is 4.8 mm inside a box collider at t = 3.133 s, 3.1 cm at 3.183 s (NoPenetration); traced in part; keeps every invariant since slow contacts squash as deep as their approach.")]
    public void RandomWorld_KeepsEveryInvariant_ForItsRegressionSeed(string seed)
    {
        WorldGen.World().Sample(spec =>
        {
            RunReport report = WorldRun.Run(spec);
            if (report.Violations.Count > 0)
            {
                throw new InvalidOperationException(string.Join("\n", report.Violations) + "\n" + spec);
            }
        }, seed: seed, iter: 1, threads: 1);
    }

    // Soak worlds still open (docs/reliability.md, "Open defects"): explicit until fixed, then moved to the list above.
    [TestCase("6YyS-mmpRkG2", Explicit = true, Reason = "open defect", Description = "Soak (180 s, 1 worker, seeds9old at 22e5312), planar, closed 3.3 m box with floor hulls: a body in a collision 2.7 cm into the floor at t = 1.46 s (NoPenetration; on 932267a its centre is 1 cm below the floor plane at 1.44 s, NoEscape); not traced.")]
    [TestCase("2cadIHzEnkG1", Explicit = true, Reason = "open defect", Description = "Soak (180 s, 1 worker, main b762212), 3D, closed 4 m box with three hulls, 1/60 s steps: a 0.19 m cylinder (never rest, thrown at 14.5 m/s) still lags behind world time after the run (CatchesUp); not traced.")]
    [TestCase("8rSkpuhGvHB2", Explicit = true, Reason = "open defect", Description = "Soak (240 s, 2 workers, main b4cc6c2), planar, closed 4.7 m box with floor boxes: a hull body (s_min 0.072) thrown at 13 m/s is in a collision 0.21 m inside a box collider from t = 0.014 s, and again 0.12-0.16 m in two boxes at 0.26-0.60 s (NoPenetration); not traced.")]
    [TestCase("41k0o4OCjVD1", Explicit = true, Reason = "open defect", Description = "Soak (240 s, 2 workers, main b4cc6c2), planar, closed 11 m box, steps up to 1/144 s: a 0.24 m cylinder (s_min 1) created at rest still lags behind world time after the run (CatchesUp); not traced.")]
    public void RandomWorld_KeepsEveryInvariant_ForItsOpenDefectSeed(string seed) => RandomWorld_KeepsEveryInvariant_ForItsRegressionSeed(seed);

    [TestCase("1NxoMdqtH_E2", Description = "A body squashing in a corner kept touching the slope beside it without closing: the pending-contact search stalled (it lagged a frame); now the touching surface is queued.")]
    [TestCase("2OKDaRHdbVq1", Description = "A hull meeting a hull vertex on vertex at 80 km: the knife-edge normal differs with round-off (an impact that differs), and the motion before it agrees.")]
    [TestCase("c5wAzUEt1n12", Description = "A body leaving a wall at zero normal speed at 83 km (1.1 cm apart at 30 and 240 Hz); fixed with the wall's bounce floor.")]
    public void SteadyWorld_GivesTheSameMotion_AtEveryStepLength_ForItsRegressionSeed(string seed)
    {
        WorldGen.Steady(120).Sample(spec =>
        {
            string? problem = StepLengthAgreement.Compare(spec);
            if (problem is not null)
            {
                throw new InvalidOperationException(problem + "\n" + spec);
            }
        }, seed: seed, iter: 1, threads: 1);
    }
}
