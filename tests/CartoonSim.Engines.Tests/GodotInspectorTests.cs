using System;
using System.Collections.Generic;
using System.Globalization;
using System.Numerics;
using System.Reflection;
using CartoonSim.Godot;
using CartoonSim.Shapes;
using NUnit.Framework;
using GodotVector2 = Godot.Vector2;

namespace CartoonSim.Engines.Tests;

/// <summary>
/// What the inspector edits: the style and shape parameters' checks and conversions, the style resource's slider ranges,
/// and the planar canvas mapping of the 2D nodes. All pure: Resource and Node instances need the engine.
/// </summary>
public class GodotInspectorTests
{
    private static readonly (string Name, (float Min, float Max) Range, Func<StyleParameters, float, StyleParameters> With)[] StyleFields =
    [
        (nameof(StyleParameters.Restitution), StyleParameters.RestitutionRange, (p, v) => p with { Restitution = v }),
        (nameof(StyleParameters.MaxStretch), StyleParameters.MaxStretchRange, (p, v) => p with { MaxStretch = v }),
        (nameof(StyleParameters.MinSquash), StyleParameters.MinSquashRange, (p, v) => p with { MinSquash = v }),
        (nameof(StyleParameters.StretchRate), StyleParameters.StretchRateRange, (p, v) => p with { StretchRate = v }),
        (nameof(StyleParameters.SquashRate), StyleParameters.SquashRateRange, (p, v) => p with { SquashRate = v }),
        (nameof(StyleParameters.RestSpeed), StyleParameters.RestSpeedRange, (p, v) => p with { RestSpeed = v }),
    ];

    private static readonly StyleParameters Valid = StyleParameters.From(CartoonStyle.Figure1);

    [Test]
    public void ToStyle_RoundTripsEveryPreset_WithNoProblems()
    {
        foreach (CartoonStyle style in new[] { CartoonStyle.Figure1, CartoonStyle.Stiff, CartoonStyle.Soft, CartoonStyle.LightAndRigid, CartoonStyle.SoftAndHeavy, CartoonStyle.Rigid })
        {
            StyleParameters p = StyleParameters.From(style);
            Assert.That(p.Problems(), Is.Empty);
            Assert.That(p.ToStyle(), Is.EqualTo(style));
        }
    }

    [Test]
    public void Problems_NamesTheFieldAndItsRange_ForEachValueOutsideIt()
    {
        foreach ((string name, (float min, float max), Func<StyleParameters, float, StyleParameters> with) in StyleFields)
        {
            foreach (float bad in new[] { BitDecrement(min), BitIncrement(max), float.NaN })
            {
                IReadOnlyList<string> problems = with(Valid, bad).Problems();
                Assert.That(problems, Has.Count.EqualTo(1), $"{name} = {bad}");
                string range = string.Create(CultureInfo.InvariantCulture, $"[{min}, {max}]");
                Assert.That(problems[0], Does.StartWith(name + " must be in " + range), $"{name} = {bad}");
                var e = Assert.Throws<ArgumentOutOfRangeException>(() => with(Valid, bad).ToStyle());
                Assert.That(e!.ParamName, Is.EqualTo(name));
            }
        }
    }

    [Test]
    public void Problems_ListsEveryBadField_WhenSeveralAreOutOfRange()
    {
        StyleParameters p = Valid with { Restitution = 2f, SquashRate = 0f, RestSpeed = -1f };
        Assert.That(p.Problems(), Has.Count.EqualTo(3));
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => p.ToStyle());
        Assert.That(e!.ParamName, Is.EqualTo("Restitution"));
        Assert.That(e.Message, Does.Contain("SquashRate").And.Contain("RestSpeed"));
    }

    [Test]
    public void Ranges_AreTheCoresRanges_AtBothEndsOfEveryField()
    {
        foreach ((string name, (float min, float max), Func<StyleParameters, float, StyleParameters> with) in StyleFields)
        {
            foreach (float ok in new[] { min, max })
            {
                StyleParameters p = with(Valid, ok);
                Assert.DoesNotThrow(() => _ = new CartoonStyle(p.Restitution, p.MaxStretch, p.MinSquash, p.StretchRate, p.SquashRate, p.RestSpeed), $"core rejects {name} = {ok}");
                Assert.That(p.ToStyle(), Is.EqualTo(new CartoonStyle(p.Restitution, p.MaxStretch, p.MinSquash, p.StretchRate, p.SquashRate, p.RestSpeed)));
            }

            foreach (float bad in new[] { BitDecrement(min), BitIncrement(max) })
            {
                StyleParameters p = with(Valid, bad);
                Assert.Throws<ArgumentOutOfRangeException>(() => _ = new CartoonStyle(p.Restitution, p.MaxStretch, p.MinSquash, p.StretchRate, p.SquashRate, p.RestSpeed), $"core accepts {name} = {bad}");
            }
        }
    }

    [Test]
    public void CartoonStyleResource_HasInspectorSlidersOverEachFieldsRange()
    {
        foreach ((string name, (float min, float max), _) in StyleFields)
        {
            PropertyInfo? property = typeof(CartoonStyleResource).GetProperty(name);
            Assert.That(property, Is.Not.Null, name);
            var export = property!.GetCustomAttribute<global::Godot.ExportAttribute>();
            Assert.That(export, Is.Not.Null, $"{name} is not exported");
            Assert.That(export!.Hint, Is.EqualTo(global::Godot.PropertyHint.Range), name);
            string[] parts = export.HintString.Split(',');
            Assert.That(float.Parse(parts[0], CultureInfo.InvariantCulture), Is.EqualTo(min), name + " slider min");
            Assert.That(float.Parse(parts[1], CultureInfo.InvariantCulture), Is.EqualTo(max), name + " slider max");
        }

        Assert.That(typeof(CartoonStyleResource).GetCustomAttribute<global::Godot.GlobalClassAttribute>(), Is.Not.Null);
        Assert.That(typeof(CartoonStyleResource).IsSubclassOf(typeof(global::Godot.Resource)), Is.True);
    }

    public static IEnumerable<TestCaseData> ValidShapes()
    {
        Vector3[] points = [new(1f, 0f, 0f), new(-1f, 0f, 0f), new(0f, 1f, 0f), new(0f, -1f, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f)];
        yield return new TestCaseData(new RestShapeParameters(ShapeKind.Sphere, 0.3f, default, 0f, 0, null), ShapeDef.Sphere(0.3f)).SetArgDisplayNames("sphere");
        yield return new TestCaseData(new RestShapeParameters(ShapeKind.Box, 0f, new Vector3(0.5f, 0.2f, 0.1f), 0f, 0, null), ShapeDef.Box(new Vector3(0.5f, 0.2f, 0.1f))).SetArgDisplayNames("box");
        yield return new TestCaseData(new RestShapeParameters(ShapeKind.Cylinder, 0.2f, default, 0.7f, 0, null), ShapeDef.Cylinder(0.2f, 0.7f)).SetArgDisplayNames("cylinder");
        yield return new TestCaseData(new RestShapeParameters(ShapeKind.Cylinder, 0.2f, default, 0.7f, 7, null), ShapeDef.Cylinder(0.2f, 0.7f, 7)).SetArgDisplayNames("prism");
        yield return new TestCaseData(new RestShapeParameters(ShapeKind.Hull, 0f, default, 0f, 0, points), ShapeDef.Sphere(1f)).SetArgDisplayNames("hull");
    }

    [TestCaseSource(nameof(ValidShapes))]
    public void ToShapeDef_BuildsTheCoreShape_FromTheFieldsItsKindUses(RestShapeParameters parameters, ShapeDef expected)
    {
        Assert.That(parameters.Problems(), Is.Empty);
        ShapeDef shape = parameters.ToShapeDef();
        if (parameters.Kind == ShapeKind.Hull)
        {
            Assert.That(shape.Kind, Is.EqualTo(ShapeKind.Hull));
            Assert.That(shape.Hull!.Vertices.Length, Is.EqualTo(6));
            return;
        }

        Assert.That(shape, Is.EqualTo(expected));
    }

    [TestCase(ShapeKind.Sphere, "Radius")]
    [TestCase(ShapeKind.Box, "HalfExtents")]
    [TestCase(ShapeKind.Cylinder, "Radius")]
    [TestCase(ShapeKind.Hull, "HullPoints")]
    public void ToShapeDef_ThrowsNamingTheField_WhenTheKindsFieldsAreMissing(ShapeKind kind, string field)
    {
        var p = new RestShapeParameters(kind, 0f, Vector3.Zero, 0f, 0, null);
        Assert.That(p.Problems()[0], Does.StartWith(field));
        var e = Assert.Throws<ArgumentException>(() => p.ToShapeDef());
        Assert.That(e!.ParamName, Is.EqualTo(field));
    }

    [Test]
    public void Problems_ExplainsTheBadField_ForSidesAndCoplanarHullPoints()
    {
        var prism = new RestShapeParameters(ShapeKind.Cylinder, 0.2f, default, 0.5f, 2, null);
        Assert.That(prism.Problems(), Is.EqualTo(new[] { "Sides must be 0 (round) or in [3, 256]; got 2." }));
        Vector3[] flat = [new(0f, 0f, 0f), new(1f, 0f, 0f), new(0f, 1f, 0f), new(1f, 1f, 0f)];
        var hull = new RestShapeParameters(ShapeKind.Hull, 0f, default, 0f, 0, flat);
        Assert.That(hull.Problems(), Has.Count.EqualTo(1));
        Assert.That(hull.Problems()[0], Does.StartWith("HullPoints: "));
        Assert.That(new RestShapeParameters(ShapeKind.Box, 0f, new Vector3(1f, 1f, 1f), 0f, 2, null).Problems(), Is.Empty, "Sides is a cylinder field");
    }

    [Test]
    public void FromCanvas_ConvertsPixelsToMetresAndFlipsY_ForEveryField()
    {
        Vector2[] polygon = [new(-40f, -20f), new(40f, -20f), new(0f, 60f)];
        RestShapeParameters p = RestShapeParameters.FromCanvas(ShapeKind.Hull, 30f, new Vector2(50f, 20f), 80f, 6, polygon, pixelsPerMetre: 100f);

        Assert.That(p.Radius, Is.EqualTo(0.3f).Within(1e-6f));
        Assert.That(p.HalfLength, Is.EqualTo(0.8f).Within(1e-6f));
        Assert.That(p.Sides, Is.EqualTo(6));
        Assert.That(p.HalfExtents, Is.EqualTo(new Vector3(0.5f, 0.2f, 0.2f)), "box depth is the smaller half extent");
        Assert.That(p.HullPoints, Has.Length.EqualTo(6));
        float depth = 0.5f * MathF.Min(0.8f, 0.8f);
        Assert.That(p.HullPoints![4], Is.EqualTo(new Vector3(0f, -0.6f, depth)), "canvas +Y (down) is world -Y");
        Assert.That(p.HullPoints[5], Is.EqualTo(new Vector3(0f, -0.6f, -depth)));
        Assert.That(p.Problems(), Is.Empty, "the extruded triangle is a valid hull");
        Assert.Throws<ArgumentOutOfRangeException>(() => RestShapeParameters.FromCanvas(ShapeKind.Sphere, 1f, default, 0f, 0, null, 0f));
    }

    [Test]
    public void ToGodotTransform2D_MapsRestSpritePixelsToTheirCanvasPoints_ForPlanarPoses()
    {
        const float ppm = 64f;
        var random = new Random(61);
        int checkedPoses = 0;
        foreach (BodyPose pose in Samples.StretchedPoses(62))
        {
            if (pose.Deformation != DeformationMode.Planar)
            {
                continue;
            }

            global::Godot.Transform2D t = pose.ToGodotTransform2D(ppm);
            for (int i = 0; i < 20; i++)
            {
                var pixel = new GodotVector2(Samples.Signed(random) * 64f, Samples.Signed(random) * 64f); // rest sprite, px, Y down
                Vector3 local = PlanarCanvas.ToWorld(pixel, ppm);                                      // the same point of the rest body, m, Y up
                GodotVector2 expected = PlanarCanvas.ToCanvas(Vector3.Transform(local, pose.Matrix), ppm);
                GodotVector2 actual = t * pixel;
                Assert.That(actual.DistanceTo(expected), Is.LessThan(1e-3f), $"stretch {pose.Stretch}");
            }

            checkedPoses++;
        }

        Assert.That(checkedPoses, Is.GreaterThan(8));
    }

    [Test]
    public void ToWorldOrientation_TurnsTheLocalXAxisWhereTheCanvasRotationPointsIt()
    {
        foreach (float rotation in new[] { 0f, 0.4f, -1.2f, 2.9f })
        {
            Quaternion q = PlanarCanvas.ToWorldOrientation(rotation);
            GodotVector2 canvasAxis = PlanarCanvas.ToCanvas(Vector3.Transform(Vector3.UnitX, q), 1f);
            Assert.That(canvasAxis.DistanceTo(new GodotVector2(MathF.Cos(rotation), MathF.Sin(rotation))), Is.LessThan(1e-6f), $"rotation {rotation}");
        }
    }

    [Test]
    public void ToCanvas_InvertsToWorld_WithTheYFlip()
    {
        var world = new Vector3(1.5f, 2f, 0f);
        GodotVector2 canvas = PlanarCanvas.ToCanvas(world, 100f);
        Assert.That((canvas.X, canvas.Y), Is.EqualTo((150f, -200f)));
        Assert.That(PlanarCanvas.ToWorld(canvas, 100f), Is.EqualTo(world));
    }

    private static float BitDecrement(float v) => MathF.BitDecrement(v);

    private static float BitIncrement(float v) => MathF.BitIncrement(v);
}
