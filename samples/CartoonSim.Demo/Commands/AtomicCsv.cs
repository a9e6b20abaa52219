using System;
using System.IO;
using System.Text;

namespace CartoonSim.Demo.Commands;

/// <summary>
/// An output file written through a temporary file next to it (whose folder is created): <see cref="Commit"/> moves
/// it into place, <see cref="Discard"/> deletes what is left, so a failed run leaves any previous file untouched.
/// </summary>
public sealed class AtomicCsv
{
    /// <summary>Plans the output <paramref name="path"/> (null: no output, every member is a no-op).</summary>
    public AtomicCsv(string? path)
    {
        if (path is null)
        {
            return;
        }

        Target = Path.GetFullPath(path);
        Temp = Target + ".tmp-" + Guid.NewGuid().ToString("N");
    }

    /// <summary>The full path of the output, or null.</summary>
    public string? Target { get; }

    /// <summary>The temporary file to write, or null once committed (or when there is no output).</summary>
    public string? Temp { get; private set; }

    /// <summary>Creates the folder and opens <paramref name="temp"/> for writing (UTF-8 without BOM).</summary>
    public static StreamWriter Open(string temp)
    {
        Directory.CreateDirectory(Path.GetDirectoryName(temp)!);
        return new StreamWriter(temp, false, new UTF8Encoding(false), 1 << 16);
    }

    /// <summary>Moves the finished temporary file onto the target.</summary>
    public void Commit()
    {
        if (Temp is not null && Target is not null)
        {
            File.Move(Temp, Target, overwrite: true);
            Temp = null;
        }
    }

    /// <summary>Deletes the temporary file if it is still there.</summary>
    public void Discard()
    {
        if (Temp is not null && File.Exists(Temp))
        {
            File.Delete(Temp);
        }
    }
}
