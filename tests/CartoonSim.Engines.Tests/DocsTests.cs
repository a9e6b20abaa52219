using System;
using System.Collections.Generic;
using System.ComponentModel;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.CompilerServices;
using System.Text.RegularExpressions;
using System.Xml.Linq;
using CartoonSim.Godot;
using NUnit.Framework;

namespace CartoonSim.Engines.Tests;

/// <summary>docs/engines.md against the code: its C# recipes are compiled files, and the Godot package documents its members.</summary>
public partial class DocsTests
{
    private static readonly string RepoRoot = FindRepoRoot();

    /// <summary>Where the recipes live: every .cs file of these compiled projects.</summary>
    private static readonly string[] RecipeDirs = ["tests/CartoonSim.Engines.Tests", "samples/CartoonSim.MonoGameSample"];

    [Test]
    public void EnginesDoc_ShowsOnlyCompiledCode_InEveryCSharpBlockExceptTheMarkedStrideScript()
    {
        string doc = File.ReadAllText(Path.Combine(RepoRoot, "docs", "engines.md")).ReplaceLineEndings("\n");
        var sources = RecipeDirs
            .SelectMany(d => Directory.EnumerateFiles(Path.Combine(RepoRoot, d), "*.cs", SearchOption.AllDirectories))
            .Where(f => !f.Contains($"{Path.DirectorySeparatorChar}obj{Path.DirectorySeparatorChar}", StringComparison.Ordinal) && !f.Contains($"{Path.DirectorySeparatorChar}bin{Path.DirectorySeparatorChar}", StringComparison.Ordinal))
            .ToDictionary(f => f, f => File.ReadAllText(f).ReplaceLineEndings("\n"));

        int compiled = 0, uncompiled = 0;
        foreach (Match block in CSharpBlock().Matches(doc))
        {
            string code = block.Groups["code"].Value;
            if (block.Groups["marker"].Success)
            {
                uncompiled++;
                Assert.That(code, Does.Contain("SyncScript"), "only the Stride script may be marked as not compiled");
                continue;
            }

            string? file = sources.FirstOrDefault(s => s.Value.Contains(code, StringComparison.Ordinal)).Key;
            Assert.That(file, Is.Not.Null, "this docs/engines.md block is in no compiled file (copy it verbatim into a recipe):\n" + code);
            compiled++;
        }

        Assert.That(compiled, Is.GreaterThanOrEqualTo(3), "a recipe each for MonoGame and Godot 3D and 2D");
        Assert.That(uncompiled, Is.EqualTo(1), "the Stride script, the one recipe that cannot compile here");
    }

    [Test]
    public void Docs_SummarisesEveryPublicMember_InTheGodotPackage()
    {
        Assembly assembly = typeof(CartoonStage).Assembly;
        string xmlPath = Path.ChangeExtension(assembly.Location, ".xml");
        var documented = XDocument.Load(xmlPath).Descendants("member")
            .Where(m => m.Element("summary") is { } s && s.Value.Trim().Length > 0 || m.Element("inheritdoc") is not null)
            .Select(m => (string)m.Attribute("name")!)
            .ToHashSet();

        var missing = new List<string>();
        foreach (Type type in assembly.GetExportedTypes())
        {
            if (IsGenerated(type))
            {
                continue;
            }

            string typeId = type.FullName!.Replace('+', '.');
            if (!documented.Contains("T:" + typeId))
            {
                missing.Add("T:" + typeId);
            }

            const BindingFlags visible = BindingFlags.DeclaredOnly | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance | BindingFlags.Static;
            foreach (MemberInfo member in type.GetMembers(visible))
            {
                if (!IsVisible(member) || IsGenerated(member) || member is Type or EventInfo || type.IsSubclassOf(typeof(Delegate))
                    || member is MethodInfo { IsSpecialName: true } or FieldInfo { IsSpecialName: true }
                    || member is ConstructorInfo c && c.GetParameters().Length == 0)
                {
                    continue; // nested types are visited on their own; accessors, enum storage, delegate plumbing and implicit constructors need no docs
                }

                string prefix = member switch
                {
                    ConstructorInfo => "M:" + typeId + ".#ctor",
                    MethodInfo => "M:" + typeId + "." + member.Name,
                    PropertyInfo => "P:" + typeId + "." + member.Name,
                    FieldInfo => "F:" + typeId + "." + member.Name,
                    _ => "?:" + typeId + "." + member.Name,
                };
                if (!documented.Any(d => d == prefix || d.StartsWith(prefix + "(", StringComparison.Ordinal) || d.StartsWith(prefix + "``", StringComparison.Ordinal)))
                {
                    missing.Add(prefix);
                }
            }
        }

        Assert.That(missing, Is.Empty, "public members of CartoonSim.Godot without a <summary> (CS1591 is off there for Godot's generated code)");
    }

    private static bool IsVisible(MemberInfo member) => member switch
    {
        MethodBase m => m.IsPublic || m.IsFamily || m.IsFamilyOrAssembly,
        FieldInfo f => f.IsPublic || f.IsFamily || f.IsFamilyOrAssembly,
        PropertyInfo p => (p.GetMethod ?? p.SetMethod) is { } a && IsVisible(a),
        _ => false,
    };

    /// <summary>Godot's generators mark their members EditorBrowsable(Never) or name them after the signal; the C# compiler marks record members CompilerGenerated.</summary>
    private static bool IsGenerated(MemberInfo member) =>
        member.GetCustomAttribute<EditorBrowsableAttribute>()?.State == EditorBrowsableState.Never
        || member.GetCustomAttribute<CompilerGeneratedAttribute>() is not null
        || member.Name.StartsWith("EmitSignal", StringComparison.Ordinal)
        || member is Type { Name: "MethodName" or "PropertyName" or "SignalName" };

    private static string FindRepoRoot()
    {
        for (DirectoryInfo? d = new(AppContext.BaseDirectory); d is not null; d = d.Parent)
        {
            if (File.Exists(Path.Combine(d.FullName, "CartoonSim.sln")))
            {
                return d.FullName;
            }
        }

        throw new DirectoryNotFoundException("CartoonSim.sln not found above " + AppContext.BaseDirectory);
    }

    [GeneratedRegex(@"(?<marker><!-- not compiled: [^\n]*-->\n)?```csharp\n(?<code>.*?)```", RegexOptions.Singleline)]
    private static partial Regex CSharpBlock();
}
