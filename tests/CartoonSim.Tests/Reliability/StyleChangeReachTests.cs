using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A style changed while a body is in a collision: the running collision keeps the squash it started with, so its
/// widest scale may exceed the new style's. The reach the search for a second surface bounds the body with was taken
/// from the new style, and a wall beside the squash was skipped unsearched: soak world 45Rm8xzGPm71 (a sphere squashing
/// on the floor in the floor-wall corner, its style changed mid-collision, 1.1 mm inside the wall).
/// </summary>
public class StyleChangeReachTests
{
    // Planar. Floor y = 0 (normal +y), wall x = 1 (normal -x). A 0.1 m sphere (s 0.25-2, k_str 1, k_sq 1) thrown down at
    // 8 m/s, its centre 0.2 m from the wall, meets the floor stretched to s_max and squashes to s_mid = 1 - 0.75 = 0.25
    // (it reaches s = 0.29 pushed by the wall): 0.1/0.29 = 0.34 m wide. Its style changed to s 0.9-1.1 once in the
    // collision (a widest scale of 1.11, a reach of 0.111 m): before, the wall was skipped and the squash went 0.145 m
    // into it; the reach now bounds the kept squash (4 x 0.1 m), and the wall is queued and pushed out of.
    [Test]
    public void CollisionSearch_FindsTheWall_WhenTheStyleNarrowsMidCollision()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        _ = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1f, 0f, 0f)));
        var style = new CartoonStyle(0.3f, 2f, 0.25f, 1f, 1f, 0.1f);
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(0.8f, 0.6f, 0f), Velocity = new Vector3(0f, -8f, 0f), Style = style });
        int step = 0;
        while (scene.World.GetMode(body) != BodyMode.Collision && step++ < 20)
        {
            scene.World.Step(1f / 240f);
        }

        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Collision), "in its collision with the floor");
        scene.World.SetStyle(body, new CartoonStyle(0.3f, 1.1f, 0.9f, 0f, 5f, 0.1f));
        float narrowest = 1f;
        double deepest = scene.StepAndWatch(body, 1f / 240f, 60, _ => narrowest = System.MathF.Min(narrowest, scene.World.GetPose(body).Stretch));
        Assert.That(narrowest, Is.LessThan(0.45f), "the kept squash is wider than 0.2 m");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "never in the floor or the wall");
    }
}
