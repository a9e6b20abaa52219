using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace CartoonSim.Benchmarks.Floor;

/// <summary>
/// A pinned array whose element 0 starts on a 64-byte boundary (a cache line, one AVX-512 vector), so no vector load
/// or store of the kernel straddles two cache lines. Pinned arrays live on the pinned object heap and never move.
/// </summary>
internal sealed class AlignedArray<T>
    where T : unmanaged
{
    private const int Alignment = 64;
    private readonly T[] _array;
    private readonly int _offset;

    public AlignedArray(int length)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(length);
        int size = Unsafe.SizeOf<T>();
        _array = GC.AllocateArray<T>(length + (Alignment / size), pinned: true);
        long address = Marshal.UnsafeAddrOfPinnedArrayElement(_array, 0).ToInt64();
        long misalignment = address % Alignment;
        _offset = misalignment == 0 ? 0 : (int)((Alignment - misalignment) / size);
        Length = length;
    }

    public int Length { get; }

    /// <summary>Element 0 (64-byte aligned).</summary>
    public ref T First => ref Unsafe.Add(ref MemoryMarshal.GetArrayDataReference(_array), _offset);

    public ref T this[int index]
    {
        get
        {
            if ((uint)index >= (uint)Length)
            {
                throw new ArgumentOutOfRangeException(nameof(index), index, $"index must be in [0, {Length}).");
            }

            return ref Unsafe.Add(ref First, index);
        }
    }
}
