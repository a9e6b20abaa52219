using System;
using System.Collections.Generic;
using System.IO;
using System.Numerics;
using System.Text.Json;

namespace CartoonSim.Scenes;

/// <summary>
/// Reads scene files (format: docs/scene-format.md). Strict: unknown or duplicate properties, wrong types, missing
/// required fields and non-finite or out-of-range values are all rejected with a <see cref="SceneFormatException"/>
/// naming the file, the JSON path and what was expected. The whole file is parsed into a <see cref="SceneDef"/>;
/// nothing is built from a file that fails.
/// </summary>
public static class SceneReader
{
    /// <summary>The only format version this reader understands.</summary>
    public const int FormatVersion = 1;

    /// <summary>Reads and parses the scene file at <paramref name="path"/> (the file name appears in error messages).</summary>
    /// <exception cref="SceneFormatException">The file is not a valid scene.</exception>
    /// <exception cref="IOException">The file cannot be read.</exception>
    public static SceneDef Load(string path)
    {
        ArgumentNullException.ThrowIfNull(path);
        return Parse(File.ReadAllText(path), Path.GetFileName(path));
    }

    /// <summary>Parses scene JSON; <paramref name="fileName"/> labels error messages.</summary>
    /// <exception cref="SceneFormatException">The text is not a valid scene.</exception>
    public static SceneDef Parse(string json, string fileName)
    {
        ArgumentNullException.ThrowIfNull(json);
        ArgumentNullException.ThrowIfNull(fileName);
        JsonDocument document;
        try
        {
            document = JsonDocument.Parse(json, new JsonDocumentOptions { CommentHandling = JsonCommentHandling.Skip, AllowTrailingCommas = true, MaxDepth = 32 });
        }
        catch (JsonException ex)
        {
            string where = ex.LineNumber is long line ? $"line {line + 1}, column {(ex.BytePositionInLine ?? 0) + 1}" : "$";
            throw new SceneFormatException(fileName, where, "invalid JSON: " + FirstSentence(ex.Message), ex);
        }

        using (document)
        {
            return new Parser(fileName).Scene(document.RootElement);
        }
    }

    private static string FirstSentence(string message)
    {
        // JsonException messages end with " Path: ..." and/or " LineNumber: ..."; the location is reported separately.
        foreach (string marker in (ReadOnlySpan<string>)[" Path:", " LineNumber:"])
        {
            int cut = message.IndexOf(marker, StringComparison.Ordinal);
            if (cut > 0)
            {
                message = message[..cut];
            }
        }

        return message;
    }

    /// <summary>Strips the " (Parameter 'x')" and "Actual value was" parts the BCL appends to argument messages.</summary>
    internal static string CoreMessage(ArgumentException ex)
    {
        string message = ex.Message;
        int cut = message.IndexOf(" (Parameter '", StringComparison.Ordinal);
        return cut >= 0 ? message[..cut] : message;
    }

    private sealed class Parser(string fileName)
    {
        private SceneFormatException Error(string path, string problem, Exception? inner = null) => new(fileName, path.Length == 0 ? "$" : path, problem, inner);

        private static string Join(string parent, string name) => parent.Length == 0 ? name : parent + "." + name;

        private static string Kind(JsonElement e) => e.ValueKind switch
        {
            JsonValueKind.Object => "an object",
            JsonValueKind.Array => "an array",
            JsonValueKind.String => $"the string \"{e.GetString()}\"",
            JsonValueKind.Number => $"the number {e.GetRawText()}",
            JsonValueKind.True or JsonValueKind.False => $"{e.GetRawText()}",
            _ => "null",
        };

        /// <summary>Calls a core constructor or factory and re-labels its ArgumentException with the JSON path.</summary>
        private T Core<T>(string path, Func<T> build)
        {
            try
            {
                return build();
            }
            catch (ArgumentException ex)
            {
                string field = string.IsNullOrEmpty(ex.ParamName) ? path : Join(path, ex.ParamName);
                throw Error(field, CoreMessage(ex), ex);
            }
        }

        public SceneDef Scene(JsonElement root)
        {
            var o = new Obj(this, root, "", "version", "name", "gravity", "deformation", "bodies", "colliders");
            if (o.Optional("version") is JsonElement v)
            {
                int version = Int(v, "version");
                if (version != FormatVersion)
                {
                    throw Error("version", $"expected format version {FormatVersion}, got {version}");
                }
            }

            string name = o.Optional("name") is JsonElement n ? String(n, "name") : string.Empty;
            Vector3 gravity = o.Optional("gravity") is JsonElement g ? Vec3(g, "gravity") : new WorldDef().Gravity;
            DeformationMode deformation = DeformationMode.Volume;
            if (o.Optional("deformation") is JsonElement d)
            {
                deformation = String(d, "deformation") switch
                {
                    "volume" => DeformationMode.Volume,
                    "planar" => DeformationMode.Planar,
                    var other => throw Error("deformation", $"expected \"volume\" or \"planar\", got \"{other}\""),
                };
            }

            var bodies = new List<SceneBody>();
            if (o.Optional("bodies") is JsonElement b)
            {
                int i = 0;
                foreach (JsonElement e in Array(b, "bodies"))
                {
                    bodies.Add(Body(e, $"bodies[{i++}]"));
                }
            }

            var colliders = new List<SceneCollider>();
            if (o.Optional("colliders") is JsonElement c)
            {
                int i = 0;
                foreach (JsonElement e in Array(c, "colliders"))
                {
                    colliders.Add(Collider(e, $"colliders[{i++}]"));
                }
            }

            // The SceneDef constructor names fields by their path from the root.
            return Core("", () => new SceneDef(name, gravity, deformation, bodies, colliders));
        }

        private SceneBody Body(JsonElement e, string path)
        {
            var o = new Obj(this, e, path, "shape", "position", "velocity", "orientation", "style", "userTag");
            SceneShape shape = Shape(o.Required("shape"), Join(path, "shape"));
            Vector3 position = Vec3(o.Required("position"), Join(path, "position"));
            Vector3 velocity = o.Optional("velocity") is JsonElement v ? Vec3(v, Join(path, "velocity")) : Vector3.Zero;
            Quaternion orientation = o.Optional("orientation") is JsonElement q ? Quat(q, Join(path, "orientation")) : Quaternion.Identity;
            CartoonStyle style = o.Optional("style") is JsonElement s ? Style(s, Join(path, "style")) : CartoonStyle.Default;
            int userTag = o.Optional("userTag") is JsonElement t ? Int(t, Join(path, "userTag")) : 0;
            return Core(path, () => new SceneBody(shape, position, velocity, orientation, style, userTag));
        }

        private SceneShape Shape(JsonElement e, string path)
        {
            string kind = KindOf(e, path, "sphere", "box", "cylinder", "hull");
            switch (kind)
            {
                case "sphere":
                {
                    var o = new Obj(this, e, path, "kind", "radius");
                    float radius = Number(o.Required("radius"), Join(path, "radius"));
                    return Core(path, () => SceneShape.Sphere(radius));
                }

                case "box":
                {
                    var o = new Obj(this, e, path, "kind", "halfExtents");
                    Vector3 halfExtents = Vec3(o.Required("halfExtents"), Join(path, "halfExtents"));
                    return Core(path, () => SceneShape.Box(halfExtents));
                }

                case "cylinder":
                {
                    var o = new Obj(this, e, path, "kind", "radius", "halfLength", "sides");
                    float radius = Number(o.Required("radius"), Join(path, "radius"));
                    float halfLength = Number(o.Required("halfLength"), Join(path, "halfLength"));
                    int sides = o.Optional("sides") is JsonElement s ? Int(s, Join(path, "sides")) : 0;
                    return Core(path, () => SceneShape.Cylinder(radius, halfLength, sides));
                }

                default:
                {
                    var o = new Obj(this, e, path, "kind", "points");
                    Vector3[] points = Points(o.Required("points"), Join(path, "points"));
                    return Core(path, () => SceneShape.Hull(points));
                }
            }
        }

        private SceneCollider Collider(JsonElement e, string path)
        {
            string kind = KindOf(e, path, "halfSpace", "box", "hull");
            bool kinematic = false;
            int userTag = 0;
            void Common(in Obj o)
            {
                kinematic = o.Optional("kinematic") is JsonElement k && Bool(k, Join(path, "kinematic"));
                userTag = o.Optional("userTag") is JsonElement t ? Int(t, Join(path, "userTag")) : 0;
            }

            switch (kind)
            {
                case "halfSpace":
                {
                    var o = new Obj(this, e, path, "kind", "normal", "point", "kinematic", "userTag");
                    Vector3 normal = Vec3(o.Required("normal"), Join(path, "normal"));
                    Vector3 point = Vec3(o.Required("point"), Join(path, "point"));
                    Common(o);
                    return Core(path, () => SceneCollider.HalfSpace(normal, point, kinematic, userTag));
                }

                case "box":
                {
                    var o = new Obj(this, e, path, "kind", "center", "halfExtents", "orientation", "kinematic", "userTag");
                    Vector3 center = Vec3(o.Required("center"), Join(path, "center"));
                    Vector3 halfExtents = Vec3(o.Required("halfExtents"), Join(path, "halfExtents"));
                    Quaternion orientation = o.Optional("orientation") is JsonElement q ? Quat(q, Join(path, "orientation")) : Quaternion.Identity;
                    Common(o);
                    return Core(path, () => SceneCollider.Box(center, halfExtents, orientation, kinematic, userTag));
                }

                default:
                {
                    var o = new Obj(this, e, path, "kind", "points", "position", "orientation", "kinematic", "userTag");
                    Vector3[] points = Points(o.Required("points"), Join(path, "points"));
                    Vector3 position = Vec3(o.Required("position"), Join(path, "position"));
                    Quaternion orientation = o.Optional("orientation") is JsonElement q ? Quat(q, Join(path, "orientation")) : Quaternion.Identity;
                    Common(o);
                    return Core(path, () => SceneCollider.Hull(points, position, orientation, kinematic, userTag));
                }
            }
        }

        private CartoonStyle Style(JsonElement e, string path)
        {
            if (e.ValueKind == JsonValueKind.String)
            {
                return Preset(e, path);
            }

            var o = new Obj(this, e, path, "preset", "restitution", "maxStretch", "minSquash", "stretchRate", "squashRate", "restSpeed");
            CartoonStyle b = o.Optional("preset") is JsonElement p ? Preset(p, Join(path, "preset")) : CartoonStyle.Default;
            float Field(string name, float fallback) => o.Optional(name) is JsonElement f ? Number(f, Join(path, name)) : fallback;
            float restitution = Field("restitution", b.Restitution);
            float maxStretch = Field("maxStretch", b.MaxStretch);
            float minSquash = Field("minSquash", b.MinSquash);
            float stretchRate = Field("stretchRate", b.StretchRate);
            float squashRate = Field("squashRate", b.SquashRate);
            float restSpeed = Field("restSpeed", b.RestSpeed);

            // CartoonStyle's parameter names are the JSON field names, so Core() yields e.g. bodies[2].style.restitution.
            return Core(path, () => new CartoonStyle(restitution, maxStretch, minSquash, stretchRate, squashRate, restSpeed));
        }

        private CartoonStyle Preset(JsonElement e, string path)
        {
            string name = String(e, path);
            return StylePresets.TryGetStyle(name, out CartoonStyle style)
                ? style
                : throw Error(path, $"expected a style object or one of the presets {string.Join(", ", StylePresets.Names)}; got \"{name}\"");
        }

        private string KindOf(JsonElement e, string path, params string[] kinds)
        {
            if (e.ValueKind != JsonValueKind.Object)
            {
                throw Error(path, $"expected an object, got {Kind(e)}");
            }

            if (!e.TryGetProperty("kind", out JsonElement k))
            {
                throw Error(Join(path, "kind"), $"missing required field (one of {string.Join(", ", kinds)})");
            }

            string kind = String(k, Join(path, "kind"));
            return System.Array.IndexOf(kinds, kind) >= 0
                ? kind
                : throw Error(Join(path, "kind"), $"expected one of {string.Join(", ", kinds)}; got \"{kind}\"");
        }

        private JsonElement.ArrayEnumerator Array(JsonElement e, string path) =>
            e.ValueKind == JsonValueKind.Array ? e.EnumerateArray() : throw Error(path, $"expected an array, got {Kind(e)}");

        private float Number(JsonElement e, string path)
        {
            if (e.ValueKind != JsonValueKind.Number)
            {
                throw Error(path, $"expected a number, got {Kind(e)}");
            }

            // Parse as float directly (not via double) so the shortest round-trip text written by SceneWriter reads back bit-exactly.
            if (!e.TryGetSingle(out float value) || !float.IsFinite(value))
            {
                throw Error(path, $"expected a finite number within float range (|x| < 3.4e38), got {e.GetRawText()}");
            }

            return value;
        }

        private int Int(JsonElement e, string path)
        {
            if (e.ValueKind != JsonValueKind.Number)
            {
                throw Error(path, $"expected an integer, got {Kind(e)}");
            }

            return e.TryGetInt32(out int value) ? value : throw Error(path, $"expected a 32-bit integer, got {e.GetRawText()}");
        }

        private bool Bool(JsonElement e, string path) => e.ValueKind switch
        {
            JsonValueKind.True => true,
            JsonValueKind.False => false,
            _ => throw Error(path, $"expected true or false, got {Kind(e)}"),
        };

        private string String(JsonElement e, string path) =>
            e.ValueKind == JsonValueKind.String ? e.GetString()! : throw Error(path, $"expected a string, got {Kind(e)}");

        private Vector3 Vec3(JsonElement e, string path)
        {
            Span<float> v = stackalloc float[3];
            Components(e, path, v, "[x, y, z]");
            return new Vector3(v[0], v[1], v[2]);
        }

        private Quaternion Quat(JsonElement e, string path)
        {
            Span<float> v = stackalloc float[4];
            Components(e, path, v, "[x, y, z, w] (a unit quaternion)");
            return new Quaternion(v[0], v[1], v[2], v[3]);
        }

        private void Components(JsonElement e, string path, Span<float> values, string shape)
        {
            if (e.ValueKind != JsonValueKind.Array || e.GetArrayLength() != values.Length)
            {
                string got = e.ValueKind == JsonValueKind.Array ? $"an array of {e.GetArrayLength()}" : Kind(e);
                throw Error(path, $"expected an array of {values.Length} numbers {shape}, got {got}");
            }

            int i = 0;
            foreach (JsonElement c in e.EnumerateArray())
            {
                values[i] = Number(c, $"{path}[{i}]");
                i++;
            }
        }

        private Vector3[] Points(JsonElement e, string path)
        {
            var points = new List<Vector3>();
            int i = 0;
            foreach (JsonElement p in Array(e, path))
            {
                points.Add(Vec3(p, $"{path}[{i++}]"));
            }

            return [.. points];
        }

        /// <summary>An object whose property names were checked against an allow-list (unknown and duplicate names rejected).</summary>
        private readonly struct Obj
        {
            private readonly Parser _parser;
            private readonly JsonElement _element;
            private readonly string _path;

            public Obj(Parser parser, JsonElement element, string path, params string[] allowed)
            {
                _parser = parser;
                _element = element;
                _path = path;
                if (element.ValueKind != JsonValueKind.Object)
                {
                    throw parser.Error(path, $"expected an object, got {Kind(element)}");
                }

                var seen = new HashSet<string>(StringComparer.Ordinal);
                foreach (JsonProperty p in element.EnumerateObject())
                {
                    if (System.Array.IndexOf(allowed, p.Name) < 0)
                    {
                        throw parser.Error(Join(path, p.Name), $"unknown property; expected one of {string.Join(", ", allowed)}");
                    }

                    if (!seen.Add(p.Name))
                    {
                        throw parser.Error(Join(path, p.Name), "duplicate property");
                    }
                }
            }

            public JsonElement? Optional(string name) => _element.TryGetProperty(name, out JsonElement v) ? v : null;

            public JsonElement Required(string name) =>
                _element.TryGetProperty(name, out JsonElement v) ? v : throw _parser.Error(Join(_path, name), "missing required field");
        }
    }
}
