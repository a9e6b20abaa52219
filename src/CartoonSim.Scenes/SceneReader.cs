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
    /// <exception cref="IOException">The file cannot be read (missing, a directory, ...).</exception>
    /// <exception cref="UnauthorizedAccessException">The file may not be read.</exception>
    public static SceneDef Load(string path)
    {
        ArgumentNullException.ThrowIfNull(path);
        if (Directory.Exists(path))
        {
            throw new IOException($"'{path}' is a directory, not a scene file.");
        }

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
        catch (ArgumentException ex) when (FindLoneSurrogate(json) >= 0)
        {
            // The text itself (not an escape in it) holds half a surrogate pair: it cannot be transcoded to UTF-8.
            int at = FindLoneSurrogate(json);
            throw new SceneFormatException(fileName, LineAndColumn(json, at), $"invalid text: a lone UTF-16 surrogate U+{(int)json[at]:X4} (half of a surrogate pair)", ex);
        }

        using (document)
        {
            return new Parser(fileName).Scene(document.RootElement);
        }
    }

    /// <summary>Index of the first char of <paramref name="text"/> that is half of a surrogate pair, or -1.</summary>
    internal static int FindLoneSurrogate(string text)
    {
        for (int i = 0; i < text.Length; i++)
        {
            if (char.IsHighSurrogate(text[i]) && i + 1 < text.Length && char.IsLowSurrogate(text[i + 1]))
            {
                i++;
            }
            else if (char.IsSurrogate(text[i]))
            {
                return i;
            }
        }

        return -1;
    }

    private static string LineAndColumn(string text, int index)
    {
        int line = 1;
        int start = 0;
        for (int i = 0; i < index; i++)
        {
            if (text[i] == '\n')
            {
                line++;
                start = i + 1;
            }
        }

        return $"line {line}, column {index - start + 1}";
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

    /// <summary>The text a style's <c>maxPhaseDuration</c> takes for "no cap" (+infinity).</summary>
    internal const string Infinity = "infinity";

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
            var o = new Obj(this, root, "", "version", "name", "gravity", "deformation", "bodyContacts", "bodies", "colliders");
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

            bool bodyContacts = o.Optional("bodyContacts") is JsonElement bc && Bool(bc, "bodyContacts");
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
            return Core("", () => new SceneDef(name, gravity, deformation, bodies, colliders, bodyContacts));
        }

        private SceneBody Body(JsonElement e, string path)
        {
            var o = new Obj(this, e, path, "shape", "position", "velocity", "orientation", "style", "mass", "density", "filter", "userTag");
            SceneShape shape = Shape(o.Required("shape"), Join(path, "shape"));
            Vector3 position = Vec3(o.Required("position"), Join(path, "position"));
            Vector3 velocity = o.Optional("velocity") is JsonElement v ? Vec3(v, Join(path, "velocity")) : Vector3.Zero;
            Quaternion orientation = o.Optional("orientation") is JsonElement q ? Quat(q, Join(path, "orientation")) : Quaternion.Identity;
            CartoonStyle style = o.Optional("style") is JsonElement s ? Style(s, Join(path, "style")) : CartoonStyle.Default;
            int userTag = o.Optional("userTag") is JsonElement t ? Int(t, Join(path, "userTag")) : 0;
            float mass = o.Optional("mass") is JsonElement m ? Number(m, Join(path, "mass")) : 0f;
            float density = o.Optional("density") is JsonElement d ? Number(d, Join(path, "density")) : 1f;
            CollisionFilter filter = o.Optional("filter") is JsonElement f ? Filter(f, Join(path, "filter")) : CollisionFilter.Default;

            // SceneBody's parameter names are the JSON field names (mass, density, ...).
            return Core(path, () => new SceneBody(shape, position, velocity, orientation, style, userTag) { Mass = mass, Density = density, Filter = filter });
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
            SceneCollider collider;
            Obj o;
            switch (kind)
            {
                case "halfSpace":
                {
                    o = new Obj(this, e, path, "kind", "normal", "point", "kinematic", "motion", "filter", "userTag");
                    Vector3 normal = Vec3(o.Required("normal"), Join(path, "normal"));
                    Vector3 point = Vec3(o.Required("point"), Join(path, "point"));
                    var (kinematic, userTag) = Common(o, path);
                    collider = Core(path, () => SceneCollider.HalfSpace(normal, point, kinematic, userTag));
                    break;
                }

                case "box":
                {
                    o = new Obj(this, e, path, "kind", "center", "halfExtents", "orientation", "kinematic", "motion", "filter", "userTag");
                    Vector3 center = Vec3(o.Required("center"), Join(path, "center"));
                    Vector3 halfExtents = Vec3(o.Required("halfExtents"), Join(path, "halfExtents"));
                    Quaternion orientation = o.Optional("orientation") is JsonElement q ? Quat(q, Join(path, "orientation")) : Quaternion.Identity;
                    var (kinematic, userTag) = Common(o, path);
                    collider = Core(path, () => SceneCollider.Box(center, halfExtents, orientation, kinematic, userTag));
                    break;
                }

                default:
                {
                    o = new Obj(this, e, path, "kind", "points", "position", "orientation", "kinematic", "motion", "filter", "userTag");
                    Vector3[] points = Points(o.Required("points"), Join(path, "points"));
                    Vector3 position = Vec3(o.Required("position"), Join(path, "position"));
                    Quaternion orientation = o.Optional("orientation") is JsonElement q ? Quat(q, Join(path, "orientation")) : Quaternion.Identity;
                    var (kinematic, userTag) = Common(o, path);
                    collider = Core(path, () => SceneCollider.Hull(points, position, orientation, kinematic, userTag));
                    break;
                }
            }

            if (o.Optional("filter") is JsonElement f)
            {
                collider = collider.WithFilter(Filter(f, Join(path, "filter")));
            }

            if (o.Optional("motion") is JsonElement m)
            {
                KinematicMotion motion = Motion(m, Join(path, "motion"));
                SceneCollider still = collider;

                // WithMotion names its fields from the collider (motion.angular, motion.waypoints[1], ...).
                collider = Core(path, () => still.WithMotion(motion));
            }

            return collider;
        }

        private (bool Kinematic, int UserTag) Common(in Obj o, string path) =>
            (o.Optional("kinematic") is JsonElement k && Bool(k, Join(path, "kinematic")),
             o.Optional("userTag") is JsonElement t ? Int(t, Join(path, "userTag")) : 0);

        private KinematicMotion Motion(JsonElement e, string path)
        {
            string kind = KindOf(e, path, "velocity", "path");
            if (kind == "velocity")
            {
                var o = new Obj(this, e, path, "kind", "linear", "angular");
                Vector3 linear = o.Optional("linear") is JsonElement l ? Vec3(l, Join(path, "linear")) : Vector3.Zero;
                Vector3 angular = o.Optional("angular") is JsonElement a ? Vec3(a, Join(path, "angular")) : Vector3.Zero;
                return Core(path, () => KinematicMotion.Velocity(linear, angular));
            }

            var p = new Obj(this, e, path, "kind", "waypoints");
            string listPath = Join(path, "waypoints");
            var waypoints = new List<KinematicWaypoint>();
            int i = 0;
            foreach (JsonElement w in Array(p.Required("waypoints"), listPath))
            {
                string at = $"{listPath}[{i++}]";
                var wo = new Obj(this, w, at, "time", "position", "orientation");
                double time = Double(wo.Required("time"), Join(at, "time"));
                Vector3 position = Vec3(wo.Required("position"), Join(at, "position"));
                Quaternion? orientation = wo.Optional("orientation") is JsonElement q ? Quat(q, Join(at, "orientation")) : null;
                waypoints.Add(new KinematicWaypoint(time, position, orientation));
            }

            return Core(path, () => KinematicMotion.Path(waypoints.ToArray()));
        }

        private CollisionFilter Filter(JsonElement e, string path)
        {
            var o = new Obj(this, e, path, "category", "mask", "group");
            CollisionFilter d = CollisionFilter.Default;
            uint category = o.Optional("category") is JsonElement c ? UInt(c, Join(path, "category")) : d.Category;
            uint mask = o.Optional("mask") is JsonElement m ? UInt(m, Join(path, "mask")) : d.Mask;
            int group = o.Optional("group") is JsonElement g ? Int(g, Join(path, "group")) : d.Group;
            return new CollisionFilter(category, mask, group);
        }

        private CartoonStyle Style(JsonElement e, string path)
        {
            if (e.ValueKind == JsonValueKind.String)
            {
                return Preset(e, path);
            }

            var o = new Obj(this, e, path, "preset", "restitution", "maxStretch", "minSquash", "stretchRate", "squashRate", "restSpeed",
                "maxPhaseDuration", "neverRest", "friction", "rolls", "rollingFriction");
            CartoonStyle b = o.Optional("preset") is JsonElement p ? Preset(p, Join(path, "preset")) : CartoonStyle.Default;
            float Field(string name, float fallback) => o.Optional(name) is JsonElement f ? Number(f, Join(path, name)) : fallback;
            float restitution = Field("restitution", b.Restitution);
            float maxStretch = Field("maxStretch", b.MaxStretch);
            float minSquash = Field("minSquash", b.MinSquash);
            float stretchRate = Field("stretchRate", b.StretchRate);
            float squashRate = Field("squashRate", b.SquashRate);
            float restSpeed = Field("restSpeed", b.RestSpeed);

            // CartoonStyle's parameter names are the JSON field names, so Core() yields e.g. bodies[2].style.restitution.
            CartoonStyle style = Core(path, () => new CartoonStyle(restitution, maxStretch, minSquash, stretchRate, squashRate, restSpeed));

            // The settings the constructor does not take: the preset's unless given.
            float maxPhase = b.MaxPhaseDuration;
            if (o.Optional("maxPhaseDuration") is JsonElement mp)
            {
                string at = Join(path, "maxPhaseDuration");
                maxPhase = mp.ValueKind == JsonValueKind.String && mp.ValueEquals(Infinity) ? float.PositiveInfinity
                    : mp.ValueKind == JsonValueKind.Number ? Number(mp, at)
                    : throw Error(at, $"expected a number > 0 or \"{Infinity}\" (no cap), got {Kind(mp)}");
                if (!(maxPhase > 0f))
                {
                    throw Error(at, $"maxPhaseDuration must be > 0 (seconds) or \"{Infinity}\"; got {mp.GetRawText()}");
                }
            }

            bool neverRest = o.Optional("neverRest") is JsonElement nr ? Bool(nr, Join(path, "neverRest")) : b.NeverRest;
            float friction = Field("friction", b.Friction);
            bool rolls = o.Optional("rolls") is JsonElement r ? Bool(r, Join(path, "rolls")) : b.Rolls;
            float rollingFriction = Field("rollingFriction", b.RollingFriction);
            style = style.WithMaxPhaseDuration(maxPhase).WithNeverRest(neverRest);
            style = Core(path, () => style.WithFriction(friction));
            return Core(path, () => style.WithRolling(rolls, rollingFriction));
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

        private string String(JsonElement e, string path)
        {
            if (e.ValueKind != JsonValueKind.String)
            {
                throw Error(path, $"expected a string, got {Kind(e)}");
            }

            try
            {
                return e.GetString()!;
            }
            catch (InvalidOperationException ex)
            {
                // An escape such as "\uD800" that is half of a surrogate pair.
                throw Error(path, $"expected valid UTF-16 text; the string {e.GetRawText()} has a lone surrogate escape (\\uD800-\\uDFFF must come in high-low pairs)", ex);
            }
        }

        private double Double(JsonElement e, string path)
        {
            if (e.ValueKind != JsonValueKind.Number)
            {
                throw Error(path, $"expected a number, got {Kind(e)}");
            }

            return e.TryGetDouble(out double value) && double.IsFinite(value) ? value : throw Error(path, $"expected a finite number, got {e.GetRawText()}");
        }

        private uint UInt(JsonElement e, string path)
        {
            if (e.ValueKind != JsonValueKind.Number)
            {
                throw Error(path, $"expected an integer, got {Kind(e)}");
            }

            return e.TryGetUInt32(out uint value) ? value : throw Error(path, $"expected an unsigned 32-bit integer in [0, 4294967295], got {e.GetRawText()}");
        }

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
                    string name;
                    try
                    {
                        name = p.Name;
                    }
                    catch (InvalidOperationException ex)
                    {
                        throw parser.Error(path, "a property name has a lone surrogate escape (\\uD800-\\uDFFF must come in high-low pairs); expected valid UTF-16 text", ex);
                    }

                    if (System.Array.IndexOf(allowed, name) < 0)
                    {
                        throw parser.Error(Join(path, name), $"unknown property; expected one of {string.Join(", ", allowed)}");
                    }

                    if (!seen.Add(name))
                    {
                        throw parser.Error(Join(path, name), "duplicate property");
                    }
                }
            }

            public JsonElement? Optional(string name) => _element.TryGetProperty(name, out JsonElement v) ? v : null;

            public JsonElement Required(string name) =>
                _element.TryGetProperty(name, out JsonElement v) ? v : throw _parser.Error(Join(_path, name), "missing required field");
        }
    }
}
