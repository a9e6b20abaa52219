using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.Shapes;
using CartoonSim.World;

namespace CartoonSim.Tests.Model;

/// <summary>How fast a free flight's shape moves about its centre at the start (the shape part of a pair contact's opening rate).</summary>
internal static class ShapeRate
{
    /// <summary>The fastest (m/s) the shape's extent moves about the centre over the first <paramref name="h"/> s, over 26 directions.</summary>
    public static float Fastest(in FreeTrajectory f, double h)
    {
        f.PoseAt(0.0, out TrajectoryPose p0);
        f.PoseAt(h, out TrajectoryPose p1);
        float fastest = 0f;
        for (int x = -1; x <= 1; x++)
        {
            for (int y = -1; y <= 1; y++)
            {
                for (int z = -1; z <= 1; z++)
                {
                    if (x == 0 && y == 0 && z == 0)
                    {
                        continue;
                    }

                    Vector3 n = Vector3.Normalize(new Vector3(x, y, z));
                    float moved = Vector3.Dot(ShapeSupport.SupportWorld(f.Shape, p1.Local, n) - ShapeSupport.SupportWorld(f.Shape, p0.Local, n), n);
                    fastest = MathF.Max(fastest, MathF.Abs(moved) / (float)h);
                }
            }
        }

        return fastest;
    }
}
