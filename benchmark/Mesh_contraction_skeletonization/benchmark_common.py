#!/usr/bin/env python3
# What the benchmark scripts that write a section of RESULTS.md share: reading and writing OFF meshes,
# random rotations, the label of the code measured, the machine, Markdown tables and the write of a
# section between its markers.
import datetime
import os
import subprocess
import sys

import numpy as np


def read_off(path):
    """Vertices (n x 3) and triangles (m x 3, polygons fanned) of an ASCII OFF file (OFF, COFF, ...;
    '#' comments; extra numbers after the coordinates or the indices ignored)."""
    with open(path, errors="replace") as f:
        lines = (l.split("#")[0].split() for l in f)
        lines = [l for l in lines if l]
    head = lines[0]
    if not head[0].endswith("OFF"):
        raise ValueError(path + ": not an OFF file")
    counts = head[1:] if len(head) > 1 else lines[1]
    first = 1 if len(head) > 1 else 2
    nv, nf = int(counts[0]), int(counts[1])
    V = np.array([[float(x) for x in l[:3]] for l in lines[first:first + nv]])
    F = []
    for l in lines[first + nv:first + nv + nf]:
        k = int(l[0])
        idx = [int(x) for x in l[1:1 + k]]
        F += [(idx[0], idx[i], idx[i + 1]) for i in range(1, k - 1)]
    return V, np.array(F, dtype=np.int64).reshape(-1, 3)


def write_off(path, V, F, fmt="%.17g"):
    """An ASCII OFF file of vertices V (coordinates written with fmt; %.17g keeps every bit) and
    triangles F, atomically (a partial file, then a rename)."""
    tmp = path + ".partial"
    with open(tmp, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        np.savetxt(f, V, fmt=fmt)
        np.savetxt(f, np.column_stack([np.full(len(F), 3), F]), fmt="%d")
    os.replace(tmp, path)


def random_rotation(rng):
    """A random rotation matrix (a normalised quaternion of 4 standard normal numbers of rng)."""
    w, x, y, z = rng.standard_normal(4)
    n = np.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def code_label(root, folders=("include", "tools")):
    """'commit ABC1234', with the folders of `folders` that have uncommitted changes in the tree `root`."""
    if os.environ.get("MCS_BENCHMARK_CODE_LABEL"):
        return os.environ["MCS_BENCHMARK_CODE_LABEL"]
    try:
        head = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "commit unknown"
    label = "commit " + head
    dirty = [d for d in folders
             if subprocess.run(["git", "-C", root, "status", "--porcelain", "--", d], stdout=subprocess.PIPE,
                               text=True).stdout.strip()]
    if dirty:
        label += " + uncommitted changes in " + " and ".join(d + "/" for d in dirty)
    return label


def machine():
    cpu = "?"
    try:
        for line in subprocess.run(["lscpu"], stdout=subprocess.PIPE, text=True).stdout.splitlines():
            if line.startswith("Model name:"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    memory = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2 ** 30
    return "%s, %d cores, %d GiB memory" % (cpu, os.cpu_count(), round(memory))


def table(header, rows, left=1):
    """A Markdown table: the first left columns aligned left, the others right."""
    out = ["| " + " | ".join(header) + " |",
           "|" + "|".join("---" if i < left else "---:" for i in range(len(header))) + "|"]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return out


def write_section(path, section, begin, end):
    """Writes `section` into the Markdown file `path` between the markers `begin` and `end`, replacing
    what is there, or appends it; atomically (a partial file, then a rename)."""
    block = begin + "\n" + section + end + "\n"
    text = open(path).read() if os.path.exists(path) else ""
    if begin in text and end in text:
        a = text.index(begin)
        b = text.index(end) + len(end)
        if text[b:b + 1] == "\n":
            b += 1
        text = text[:a] + block + text[b:]
    else:
        text = text.rstrip("\n") + ("\n\n" if text else "") + block
    tmp = path + ".partial"
    open(tmp, "w").write(text)
    os.replace(tmp, path)


def utc(t):
    """A time stamp for a section's "Measured" line."""
    return datetime.datetime.fromtimestamp(t, datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")


def load_average():
    """The 1, 5 and 15 minute load averages, as /proc/loadavg gives them."""
    return " ".join(open("/proc/loadavg").read().split()[:3])


def print_section(section, output, begin, end):
    """Prints a script's section and, with `output` (its --output), writes it there between its markers."""
    sys.stdout.write(section)
    if output:
        write_section(output, section, begin, end)
        print("wrote the section into " + output, file=sys.stderr)
