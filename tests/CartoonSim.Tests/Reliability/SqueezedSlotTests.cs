using System;
using System.Numerics;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Issue 9 (soak world <c>4imIa5FCwLw1</c>): when a body is squeezed (docs/reliability.md, "Known limits": a body between
/// two facing surfaces closer than its width penetrates one of them). A cylinder landing at 6.2 m/s between the left wall
/// and two floor wedges side by side squashed to s = 0.31 (0.98 m across) in the 0.657 m between the wall and the upright
/// faces (x = -2.0503 and x = -1.3970 / -1.3933); at t = 0.667 s, un-squashing (s = 0.38) and turned, it was 0.1174 m in the
/// wall and 3.7 mm from the taller wedge's face: 0.657 + 0.1174 - 0.0037 = 0.771 m wide in a 0.657 m slot. The harness
/// only counted a body touching both surfaces (within 1 mm) as squeezed; it now counts one whose push out of the surface
/// it penetrates would close the gap to the facing one.
/// </summary>
public class SqueezedSlotTests
{
    private static readonly Vector3 Right = Vector3.UnitX;

    [Test]
    public void Squeezed_Holds_WhenTheFacingSurfaceIsCloserThanThePenetration()
    {
        // The seed's body at 0.667 s: 0.1174 m in the wall (normal +x), 3.7 mm from the wedge's face (normal -x).
        Assert.That(WorldRun.Squeezed([-0.1174f, 0.0037f], [Right, -Right]), Is.True);
    }

    [Test]
    public void Squeezed_Fails_WhenTheBodyFitsBetweenTheSurfaces()
    {
        // 0.1174 m in the wall with 0.2 m to spare on the other side: pushed out, it fits, and the penetration is a defect.
        Assert.That(WorldRun.Squeezed([-0.1174f, 0.2f], [Right, -Right]), Is.False);
        // The gap equals the penetration plus the 1 mm touch: just fits.
        Assert.That(WorldRun.Squeezed([-0.1174f, 0.1185f], [Right, -Right]), Is.False);
    }

    [Test]
    public void Squeezed_Holds_WhenTheBodyTouchesBothFacingSurfaces()
    {
        // The rule as it was: both within 1 mm.
        Assert.That(WorldRun.Squeezed([-0.05f, 0.0009f], [Right, -Right]), Is.True);
    }

    [Test]
    public void Squeezed_ScalesThePenetrationByTheCosine_WhenTheSurfacesAreNotParallel()
    {
        // Normals 126.9 degrees apart (cosine -0.6): a push of 0.1 m out of the first closes 0.06 m of the gap to the second.
        Vector3 tilted = new(-0.6f, 0.8f, 0f);
        Assert.That(WorldRun.Squeezed([-0.1f, 0.05f], [Right, tilted]), Is.True);
        Assert.That(WorldRun.Squeezed([-0.1f, 0.07f], [Right, tilted]), Is.False);
    }

    [Test]
    public void Squeezed_Fails_WhenTheSurfacesDoNotFaceEachOther()
    {
        // A floor and a wall (90 degrees apart) form a corner, not a slot: a body in one can always leave it.
        Assert.That(WorldRun.Squeezed([-0.1f, 0f], [Right, Vector3.UnitY]), Is.False);
    }
}
