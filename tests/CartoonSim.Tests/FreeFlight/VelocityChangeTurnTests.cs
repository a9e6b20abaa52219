using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>
/// A velocity the game sets or adds between steps turns a moving body's axis onto it at once, at the change's own
/// instant (as a take-off from a collider does, TakeOffRollTests): left to the end of the first step after it, the
/// minimal rotation from an axis off the new path's plane would go onto whichever velocity that step ends at, and the
/// roll about the axis would follow the step length. These runs change the velocity at a time on both grids to one far off
/// the axis and out of the old path's plane, step at 30 and 240 Hz, and compare the orientation and centre at every
/// 1/30 s after. With the turn in SetVelocity and AddVelocity removed, the axis is still 60 degrees off the velocity
/// after the change, and the two rates are 0.049 rad apart 1/30 s later.
/// </summary>
public sealed class VelocityChangeTurnTests
{
    /// <summary>How the velocity is changed.</summary>
    public enum Change
    {
        /// <summary><see cref="CartoonWorld.SetVelocity"/> in flight, 60 degrees off the axis and out of the path's plane.</summary>
        Set,

        /// <summary><see cref="CartoonWorld.AddVelocity"/> to the same velocity.</summary>
        Add,

        /// <summary>SetVelocity in flight to a steep path inside its apex window (0.5 m/s across gravity, rising at 0.5 m/s).</summary>
        SetSteep,

        /// <summary>SetVelocity on the box come to rest on a floor (it wakes).</summary>
        SetAtRest,
    }

    /// <summary>The new velocity: |v| long, 60 degrees off <paramref name="v"/>, turned out of the plane of <paramref name="v"/> and gravity (-y).</summary>
    private static Vector3 OffAxis(Vector3 v)
    {
        Vector3 u = Vector3.Normalize(v);
        return v.Length() * ((0.5f * u) + (MathF.Sqrt(3f) / 2f * Vector3.UnitZ));
    }

    /// <summary>
    /// A stretching box (Figure 1 style), thrown at (3, 4, 0) m/s with no collider or left to rest on a floor, its
    /// velocity changed as <paramref name="change"/> says, stepped at <paramref name="rate"/> Hz to 0.5 s after the
    /// change: its state at every 1/30 s from the change, and the axis's angle from the velocity just after it.
    /// </summary>
    private static (List<(Double3 Center, Quaternion Orientation)> Samples, float AxisOffVelocity) Run(int rate, Change change)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        bool atRest = change == Change.SetAtRest;
        if (atRest)
        {
            world.AddCollider(ColliderDef.Floor(0f));
        }

        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.3f, 0.2f, 0.1f)),
            Position = atRest ? new Vector3(0f, 0.3f, 0f) : Vector3.Zero,
            Velocity = atRest ? Vector3.Zero : new Vector3(3f, 4f, 0f),
            Style = CartoonStyle.Figure1,
        });
        // The change at t = 0.5 s in flight, at t = 2 s for the box come to rest on the floor (times on both grids).
        double changeAt = atRest ? 2.0 : 0.5;
        var samples = new List<(Double3, Quaternion)>();
        float axisOff = float.NaN;
        int perSample = rate / 30;
        for (int k = 1; k <= rate * (changeAt + 0.5); k++)
        {
            world.Step(1f / rate);
            if (k == (int)(rate * changeAt))
            {
                // In flight at t = 0.5 s the velocity is (3, -0.905, 0) m/s at both rates (free flight is exact on any grid).
                Vector3 v = world.GetMotion(box).Velocity;
                Vector3 target = change switch
                {
                    Change.SetSteep => new Vector3(0.3f, 0.5f, 0.4f),
                    Change.SetAtRest => new Vector3(2f, 3f, 1.5f),
                    _ => OffAxis(v),
                };
                if (atRest)
                {
                    Assert.That(world.GetMode(box), Is.EqualTo(BodyMode.Rest), "mode before the change");
                }

                if (change != Change.Add)
                {
                    world.SetVelocity(box, target);
                }
                else
                {
                    world.AddVelocity(box, target - v);
                }

                Vector3 axis = world.GetDeformation(box).PrincipalAxis * world.GetDeformation(box).ForwardSign;
                Vector3 now = world.GetMotion(box).Velocity;
                // atan2 of the cross and dot products: acos near 1 cannot resolve float angles under ~3e-4 rad.
                Vector3 u = Vector3.Normalize(now);
                axisOff = MathF.Atan2(Vector3.Cross(axis, u).Length(), Vector3.Dot(axis, u));
            }

            if (k % perSample == 0 && k >= rate * changeAt)
            {
                samples.Add((world.ExactCenter(box), world.GetDeformation(box).Orientation));
            }
        }

        return (samples, axisOff);
    }

    [TestCase(Change.Set)]
    [TestCase(Change.Add)]
    [TestCase(Change.SetSteep)]
    [TestCase(Change.SetAtRest)]
    public void StretchedBox_TurnsTheSameAtEveryStepLength_WhenItsVelocityIsChangedOffItsAxis(Change change)
    {
        var (a, offA) = Run(30, change);
        var (b, offB) = Run(240, change);
        if (change != Change.SetSteep)
        {
            // Not steep: the axis lies on the new velocity as soon as it is set, not a step later (left to the first
            // step's end, it is 60 degrees off here, and 2.8 degrees apart between the rates 1/30 s on).
            Assert.That(offA, Is.LessThan(1e-5f), "axis off the new velocity just after the change, 30 Hz (rad)");
            Assert.That(offB, Is.LessThan(1e-5f), "axis off the new velocity just after the change, 240 Hz (rad)");
        }

        Assert.That(a.Count, Is.EqualTo(16), "samples over the 0.5 s from the change");
        Assert.That(b.Count, Is.EqualTo(a.Count), "samples");
        AssertSameMotion(a, b);
    }

    private static void AssertSameMotion(List<(Double3 Center, Quaternion Orientation)> a, List<(Double3 Center, Quaternion Orientation)> b)
    {
        for (int s = 0; s < a.Count; s++)
        {
            // The same turns from the same start give the same quaternion sign: twice the length of the difference is
            // the angle between them to first order (a quaternion's float round-off is ~1e-7).
            Quaternion d = a[s].Orientation - b[s].Orientation;
            double angle = 2.0 * Math.Sqrt((double)d.X * d.X + (double)d.Y * d.Y + (double)d.Z * d.Z + (double)d.W * d.W);
            Assert.That(angle, Is.LessThan(1e-5), $"orientations apart at sample {s} (rad)");
            Assert.That((a[s].Center - b[s].Center).Length(), Is.LessThan(1e-5), $"centres apart at sample {s} (m)");
        }
    }
}
