using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>The take-off stretch (docs/model.md, "Decision (the take-off stretch)"): the shape a take-off speed gives is kept out of the colliders beside the surface left.</summary>
public class TakeOffStretchTests
{
    /// <summary>Records how deep (m) the body is in the floor at each of its impacts with it (negative inside), read at the impact instant.</summary>
    private sealed class FloorDepthAtImpact : IImpactResponse
    {
        public ColliderId Floor;
        public readonly List<float> Depths = new();

        public void OnImpact(CartoonWorld world, in CartoonEvent impact, int worker, ref Vector3 velocityOut)
        {
            if (impact.Collider == Floor)
            {
                Depths.Add(world.SignedDistance(impact.Body, Floor, out _));
            }
        }
    }

    /// <summary>
    /// Regression (the 300-body ball pit on main fbac214, body 36 at step 75): a ball leaving a wall beside the floor its
    /// collision had pushed it out of, its take-off speed cut by the energy rule from 1.46 to 1.29 m/s, took the free
    /// stretch of that speed at once (s 1.064 to 1.057), widened 0.56 mm into the floor and flew on inside it. Here the
    /// two stretches differ by a restyle instead. No gravity: a ball (r 0.2 m, s_max 1.5, k_st 0.1, restitution 1) flies
    /// along -x at 2 m/s (rising at 2 mm/s) into a wall, its lowest point 20 um over the floor: stretched to s(2) =
    /// (0.2 x 1.5 + 1) / 1.2 = 1.0833, it is 0.2 / sqrt(s) = 0.19215 m tall about its centre. In its collision its style
    /// turns to k_st 0.05, whose free stretch at 2 m/s is (0.1 x 1.5 + 1) / 1.1 = 1.0455: 0.19560 m tall, 3.45 mm more.
    /// The collision ends at its planned s_out = 1.0833, touching the floor; stretched at once, the ball flew 2.71 mm
    /// inside the floor until the step's end, where its search met the floor from inside. Now its stretch relaxes from
    /// the collision's and it meets the floor in the contact skin (1e-5 m), from outside.
    /// </summary>
    [Test]
    public void TakeOff_MeetsTheFloorFromOutside_WhenItsFreeStretchWouldWidenItIntoTheFloor()
    {
        var scene = new Scene(new WorldDef { Gravity = Vector3.Zero });
        ColliderId floor = scene.Add(ColliderDef.Floor());
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-1f, 0f, 0f)));
        var depths = new FloorDepthAtImpact { Floor = floor };
        scene.World.ImpactResponse = depths;
        float half = 0.2f / MathF.Sqrt(1.3f / 1.2f);
        CartoonStyle style = CartoonStyle.Stiff.WithRestitution(1f);
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Position = new Vector3(-0.5f, half + 2e-5f, 0f), Velocity = new Vector3(-2f, 0.002f, 0f), Style = style });
        bool restyled = false;
        bool tookOff = false;
        double minGap = double.PositiveInfinity;
        for (int k = 0; k < 240; k++)
        {
            scene.World.Step(1f / 600f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                tookOff |= restyled && e.Kind == CartoonEventKind.TakeOff && e.Collider != floor;
            }

            if (!restyled && scene.World.GetPose(ball).Mode == BodyMode.Collision)
            {
                scene.World.SetStyle(ball, style.WithRates(0.05f, 1f));
                restyled = true;
            }

            minGap = Math.Min(minGap, scene.Gap(ball, 0));
        }

        Assert.That(tookOff, Is.True, "setup: restyled in its wall collision, it left the wall");
        Assert.That(depths.Depths, Is.Not.Empty, "setup: it meets the floor after the wall");
        Assert.That(depths.Depths, Has.All.GreaterThanOrEqualTo(-1e-4f), "depth in the floor (m) at each impact with it");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4), "gap to the floor after every step (m)");
    }
}
