using System;
using System.Diagnostics.CodeAnalysis;
using System.Reflection;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace CartoonSim.Snapshots;

/// <summary>
/// Which bytes of a blittable struct are fields and which are padding, found once per type by reflection: each field of
/// a probe whose bytes are all 0xFF is cleared in turn, which shows where it lies, and nested structs (inline arrays
/// tiled) are probed the same way. Padding bytes hold whatever the JIT left there and differ between equal states, so the
/// state hash clears them before hashing. The mask is tiled to about 2 KiB so runs of elements are masked in one pass.
/// The world field of a handle (<see cref="BodyId"/>, <see cref="ColliderId"/>) is masked out too: which world a handle
/// names is the world's identity, not its state, so two worlds in the same state hash alike whatever order they were
/// created in. If reflection cannot see a type's fields (a trimmed or AOT build without its metadata), every byte counts.
/// </summary>
internal static class PaddingMask<T>
    where T : unmanaged
{
    /// <summary>The tiled mask (0xFF for field bytes, 0 for padding): a whole number of elements.</summary>
    public static readonly byte[] Tile = Build();

    /// <summary>True when the type has padding (otherwise its bytes are hashed as they are).</summary>
    public static readonly bool HasPadding = Array.IndexOf(Tile, (byte)0) >= 0;

    /// <summary>Byte offsets, within one element, of the world field of every handle the type holds (retargeted on restore).</summary>
    public static readonly int[] Identities = FindIdentities();

    private static int[] FindIdentities()
    {
        var found = new System.Collections.Generic.List<int>();
        PaddingProbe.Fields(typeof(T), Unsafe.SizeOf<T>(), found, 0);
        return found.ToArray();
    }

    private static byte[] Build()
    {
        int size = Unsafe.SizeOf<T>();
        bool[] fields = PaddingProbe.Fields(typeof(T), size, null, 0);
        int count = Math.Max(1, 2048 / size);
        byte[] tile = new byte[size * count];
        for (int k = 0; k < count; k++)
        {
            for (int b = 0; b < size; b++)
            {
                tile[k * size + b] = fields[b] ? (byte)0xFF : (byte)0;
            }
        }

        return tile;
    }
}

/// <summary>The reflection probe behind <see cref="PaddingMask{T}"/>.</summary>
internal static class PaddingProbe
{
    private const BindingFlags Instance = BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic;

    /// <summary>For each of the <paramref name="size"/> bytes of <paramref name="type"/>: true when it belongs to a field.</summary>
    [UnconditionalSuppressMessage("Trimming", "IL2070", Justification = "Instance fields of value types are never trimmed (they make the layout); without metadata the probe finds no fields and every byte counts.")]
    [UnconditionalSuppressMessage("Trimming", "IL2072", Justification = "As above: the field types are value types whose fields are kept.")]
    [UnconditionalSuppressMessage("Trimming", "IL2075", Justification = "As above.")]
    [UnconditionalSuppressMessage("Trimming", "IL2067", Justification = "Value types need no constructor to be boxed uninitialized.")]
    public static bool[] Fields(Type type, int size, System.Collections.Generic.List<int>? identities, int offset)
    {
        var mask = new bool[size];
        try
        {
            if (type.IsPrimitive || type.IsEnum)
            {
                Array.Fill(mask, true);
                return mask;
            }

            FieldInfo[] fields = type.GetFields(Instance);
            if (fields.Length == 0)
            {
                Array.Fill(mask, true);
                return mask;
            }

            InlineArrayAttribute? inline = type.GetCustomAttribute<InlineArrayAttribute>();
            if (inline is not null)
            {
                int element = size / inline.Length;
                bool[] one = Fields(fields[0].FieldType, element, null, 0);
                if (identities is not null)
                {
                    var inner = new System.Collections.Generic.List<int>();
                    Fields(fields[0].FieldType, element, inner, 0);
                    for (int k = 0; k < inline.Length; k++)
                    {
                        foreach (int at in inner)
                        {
                            identities.Add(offset + k * element + at);
                        }
                    }
                }

                for (int k = 0; k < inline.Length; k++)
                {
                    Array.Copy(one, 0, mask, k * element, element);
                }

                return mask;
            }

            byte[] full = new byte[size];
            Array.Fill(full, (byte)0xFF);
            foreach (FieldInfo field in fields)
            {
                object probe = RuntimeHelpers.GetUninitializedObject(type);
                Overwrite(probe, full);
                field.SetValue(probe, RuntimeHelpers.GetUninitializedObject(field.FieldType));
                byte[] after = BytesOf(probe, size);
                int start = Array.FindIndex(after, b => b != 0xFF);
                int end = Array.FindLastIndex(after, b => b != 0xFF) + 1;
                if (start < 0)
                {
                    // A field whose zero is not all-zero bits cannot be located: count every byte.
                    Array.Fill(mask, true);
                    return mask;
                }

                bool identity = (type == typeof(BodyId) || type == typeof(ColliderId)) && field.Name == nameof(BodyId.World);
                if (!identity)
                {
                    bool[] inner = Fields(field.FieldType, end - start, identities, offset + start);
                    Array.Copy(inner, 0, mask, start, end - start);
                }
                else
                {
                    identities?.Add(offset + start);
                }
            }
        }
        catch (Exception e) when (e is NotSupportedException or InvalidOperationException or ArgumentException or MemberAccessException or TargetException)
        {
            Array.Fill(mask, true);
        }

        return mask;
    }

    private static void Overwrite(object boxed, byte[] bytes)
    {
        Span<byte> target = MemoryMarshal.CreateSpan(ref Unsafe.As<RawData>(boxed).Data, bytes.Length);
        bytes.CopyTo(target);
    }

    private static byte[] BytesOf(object boxed, int size) =>
        MemoryMarshal.CreateReadOnlySpan(ref Unsafe.As<RawData>(boxed).Data, size).ToArray();

    /// <summary>The layout of a boxed value: the method table pointer, then the value's bytes (reached through <see cref="Data"/>).</summary>
    private sealed class RawData
    {
        public byte Data;
    }
}
