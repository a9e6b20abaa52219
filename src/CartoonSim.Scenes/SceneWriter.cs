using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Numerics;
using System.Text;
using System.Text.Json;
using CartoonSim.Colliders;
using CartoonSim.Shapes;

namespace CartoonSim.Scenes;

/// <summary>
/// Writes a <see cref="SceneDef"/> as scene JSON that <see cref="SceneReader"/> reads back to an equal scene: floats
/// in shortest round-trip form, vectors as compact <c>[x, y, z]</c> arrays, styles equal to a preset by name,
/// <c>\n</c> line endings. Deterministic: the same scene always gives the same text.
/// </summary>
public static class SceneWriter
{
    /// <summary>The scene as JSON text (ends with a newline).</summary>
    public static string Write(SceneDef scene)
    {
        ArgumentNullException.ThrowIfNull(scene);
        using var stream = new MemoryStream();
        using (var w = new Utf8JsonWriter(stream, new JsonWriterOptions { Indented = true }))
        {
            WriteScene(w, scene);
        }

        string text = Encoding.UTF8.GetString(stream.GetBuffer(), 0, (int)stream.Length);
        return text.Replace("\r\n", "\n", StringComparison.Ordinal) + "\n";
    }

    /// <summary>Writes the scene to <paramref name="path"/> (UTF-8, no BOM) via a temporary file, so a failed write leaves no partial file.</summary>
    public static void Save(SceneDef scene, string path)
    {
        ArgumentNullException.ThrowIfNull(path);
        string text = Write(scene);
        string full = Path.GetFullPath(path);
        string temp = full + ".tmp-" + Guid.NewGuid().ToString("N");
        try
        {
            File.WriteAllText(temp, text, new UTF8Encoding(false));
            File.Move(temp, full, overwrite: true);
        }
        finally
        {
            if (File.Exists(temp))
            {
                File.Delete(temp);
            }
        }
    }

    private static void WriteScene(Utf8JsonWriter w, SceneDef scene)
    {
        w.WriteStartObject();
        w.WriteNumber("version", SceneReader.FormatVersion);
        w.WriteString("name", scene.Name);
        WriteVector(w, "gravity", scene.Gravity);
        w.WriteString("deformation", scene.Deformation == DeformationMode.Planar ? "planar" : "volume");
        if (scene.BodyContacts)
        {
            // Written only when on, so files of scenes without body contacts read and write back unchanged.
            w.WriteBoolean("bodyContacts", true);
        }

        w.WriteStartArray("bodies");
        foreach (SceneBody body in scene.Bodies)
        {
            WriteBody(w, body);
        }

        w.WriteEndArray();
        w.WriteStartArray("colliders");
        foreach (SceneCollider collider in scene.Colliders)
        {
            WriteCollider(w, collider);
        }

        w.WriteEndArray();
        w.WriteEndObject();
    }

    private static void WriteBody(Utf8JsonWriter w, SceneBody body)
    {
        w.WriteStartObject();
        w.WritePropertyName("shape");
        WriteShape(w, body.Shape);
        WriteVector(w, "position", body.Position);
        WriteVector(w, "velocity", body.Velocity);
        WriteRaw(w, "orientation", Quat(body.Orientation));
        WriteStyle(w, body.Style);
        if (body.Mass != 0f)
        {
            w.WriteNumber("mass", body.Mass);
        }

        if (body.Density != 1f)
        {
            w.WriteNumber("density", body.Density);
        }

        WriteFilter(w, body.Filter);
        w.WriteNumber("userTag", body.UserTag);
        w.WriteEndObject();
    }

    /// <summary>A preset's name; else the preset plus the extra settings when the six paper parameters are a preset's; else all six and the non-default extras.</summary>
    private static void WriteStyle(Utf8JsonWriter w, in CartoonStyle s)
    {
        if (StylePresets.TryGetName(s, out string preset))
        {
            w.WriteString("style", preset);
            return;
        }

        w.WriteStartObject("style");
        var paper = new CartoonStyle(s.Restitution, s.MaxStretch, s.MinSquash, s.StretchRate, s.SquashRate, s.RestSpeed);
        if (StylePresets.TryGetName(paper, out preset))
        {
            w.WriteString("preset", preset);
        }
        else
        {
            w.WriteNumber("restitution", s.Restitution);
            w.WriteNumber("maxStretch", s.MaxStretch);
            w.WriteNumber("minSquash", s.MinSquash);
            w.WriteNumber("stretchRate", s.StretchRate);
            w.WriteNumber("squashRate", s.SquashRate);
            w.WriteNumber("restSpeed", s.RestSpeed);
        }

        if (s.MaxPhaseDuration != CartoonStyle.DefaultMaxPhaseDuration)
        {
            if (float.IsPositiveInfinity(s.MaxPhaseDuration))
            {
                w.WriteString("maxPhaseDuration", SceneReader.Infinity);
            }
            else
            {
                w.WriteNumber("maxPhaseDuration", s.MaxPhaseDuration);
            }
        }

        if (s.NeverRest)
        {
            w.WriteBoolean("neverRest", true);
        }

        if (s.Friction != CartoonStyle.DefaultFriction)
        {
            w.WriteNumber("friction", s.Friction);
        }

        if (s.Rolls)
        {
            w.WriteBoolean("rolls", true);
        }

        if (s.RollingFriction != CartoonStyle.DefaultRollingFriction)
        {
            w.WriteNumber("rollingFriction", s.RollingFriction);
        }

        w.WriteEndObject();
    }

    /// <summary>Writes <c>filter</c> unless it is the default (collides with everything).</summary>
    private static void WriteFilter(Utf8JsonWriter w, in CollisionFilter filter)
    {
        if (filter == CollisionFilter.Default)
        {
            return;
        }

        w.WritePropertyName("filter");
        w.WriteRawValue(
            $"{{\"category\": {filter.Category.ToString(CultureInfo.InvariantCulture)}, \"mask\": {filter.Mask.ToString(CultureInfo.InvariantCulture)}, \"group\": {filter.Group.ToString(CultureInfo.InvariantCulture)}}}",
            skipInputValidation: true);
    }

    private static void WriteMotion(Utf8JsonWriter w, KinematicMotion motion)
    {
        w.WriteStartObject("motion");
        if (motion.Kind == KinematicMotionKind.Velocity)
        {
            w.WriteString("kind", "velocity");
            WriteVector(w, "linear", motion.LinearVelocity);
            WriteVector(w, "angular", motion.AngularVelocity);
        }
        else
        {
            w.WriteString("kind", "path");
            w.WriteStartArray("waypoints");
            foreach (KinematicWaypoint p in motion.Waypoints)
            {
                w.WriteStartObject();
                WriteRaw(w, "time", p.Time.ToString("R", CultureInfo.InvariantCulture));
                WriteVector(w, "position", p.Position);
                if (p.Orientation is Quaternion q)
                {
                    WriteRaw(w, "orientation", Quat(q));
                }

                w.WriteEndObject();
            }

            w.WriteEndArray();
        }

        w.WriteEndObject();
    }

    private static void WriteShape(Utf8JsonWriter w, SceneShape shape)
    {
        w.WriteStartObject();
        switch (shape.Kind)
        {
            case ShapeKind.Sphere:
                w.WriteString("kind", "sphere");
                w.WriteNumber("radius", shape.Radius);
                break;
            case ShapeKind.Box:
                w.WriteString("kind", "box");
                WriteVector(w, "halfExtents", shape.HalfExtents);
                break;
            case ShapeKind.Cylinder:
                w.WriteString("kind", "cylinder");
                w.WriteNumber("radius", shape.Radius);
                w.WriteNumber("halfLength", shape.HalfLength);
                w.WriteNumber("sides", shape.Sides);
                break;
            default:
                w.WriteString("kind", "hull");
                WritePoints(w, shape.Points);
                break;
        }

        w.WriteEndObject();
    }

    private static void WriteCollider(Utf8JsonWriter w, SceneCollider c)
    {
        w.WriteStartObject();
        switch (c.Kind)
        {
            case ColliderKind.HalfSpace:
                w.WriteString("kind", "halfSpace");
                WriteVector(w, "normal", c.Normal);
                WriteVector(w, "point", c.Position);
                break;
            case ColliderKind.Box:
                w.WriteString("kind", "box");
                WriteVector(w, "center", c.Position);
                WriteVector(w, "halfExtents", c.HalfExtents);
                WriteRaw(w, "orientation", Quat(c.Orientation));
                break;
            default:
                w.WriteString("kind", "hull");
                WritePoints(w, c.Points);
                WriteVector(w, "position", c.Position);
                WriteRaw(w, "orientation", Quat(c.Orientation));
                break;
        }

        w.WriteBoolean("kinematic", c.IsKinematic);
        if (c.Motion is KinematicMotion motion)
        {
            WriteMotion(w, motion);
        }

        WriteFilter(w, c.Filter);
        w.WriteNumber("userTag", c.UserTag);
        w.WriteEndObject();
    }

    private static void WritePoints(Utf8JsonWriter w, IReadOnlyList<Vector3> points)
    {
        w.WriteStartArray("points");
        foreach (Vector3 p in points)
        {
            w.WriteRawValue(Vec(p), skipInputValidation: true);
        }

        w.WriteEndArray();
    }

    private static void WriteVector(Utf8JsonWriter w, string name, Vector3 v) => WriteRaw(w, name, Vec(v));

    private static void WriteRaw(Utf8JsonWriter w, string name, string json)
    {
        w.WritePropertyName(name);
        w.WriteRawValue(json, skipInputValidation: true);
    }

    private static string Vec(Vector3 v) => $"[{F(v.X)}, {F(v.Y)}, {F(v.Z)}]";

    private static string Quat(Quaternion q) => $"[{F(q.X)}, {F(q.Y)}, {F(q.Z)}, {F(q.W)}]";

    /// <summary>Shortest text that parses back to the same float (values are finite: scenes are validated).</summary>
    internal static string F(float value) => value.ToString("R", CultureInfo.InvariantCulture);
}
