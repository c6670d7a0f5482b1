# A YCB google_16k-like mesh: ~16k vertices on a bumpy closed surface (a deformed UV sphere),
# binary little endian with x y z nx ny nz and a uchar/int face list, as nontextured.ply.
import math, struct, sys
rings, segs = 126, 128   # 125*128+2 = 16002 vertices
verts = []
verts.append((0, 0, 0.05))
for i in range(1, rings):
    th = math.pi * i / rings
    for j in range(segs):
        ph = 2 * math.pi * j / segs
        r = 0.05 * (1 + 0.08 * math.sin(5 * ph) * math.sin(3 * th))
        verts.append((0.9 * r * math.sin(th) * math.cos(ph), 0.6 * r * math.sin(th) * math.sin(ph), r * math.cos(th)))
verts.append((0, 0, -0.05))
faces = []
n = len(verts)
for j in range(segs):
    faces.append((0, 1 + j, 1 + (j + 1) % segs))
for i in range(rings - 2):
    a, b = 1 + i * segs, 1 + (i + 1) * segs
    for j in range(segs):
        j1 = (j + 1) % segs
        faces.append((a + j, b + j, b + j1)); faces.append((a + j, b + j1, a + j1))
last = 1 + (rings - 2) * segs
for j in range(segs):
    faces.append((last + j, n - 1, last + (j + 1) % segs))
def normal(v):
    l = math.sqrt(sum(c * c for c in v)) or 1
    return tuple(c / l for c in v)
fmt = sys.argv[2] if len(sys.argv) > 2 else "binary"
with open(sys.argv[1], "wb") as f:
    kind = "binary_little_endian" if fmt == "binary" else "ascii"
    f.write(f"ply\nformat {kind} 1.0\ncomment generated like YCB google_16k nontextured.ply\nelement vertex {n}\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nelement face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n".encode())
    if fmt == "binary":
        for v in verts: f.write(struct.pack("<6f", *v, *normal(v)))
        for t in faces: f.write(struct.pack("<B3i", 3, *t))
    else:
        for v in verts: f.write(("%g %g %g %g %g %g\n" % (*v, *normal(v))).encode())
        for t in faces: f.write(("3 %d %d %d\n" % t).encode())
print(n, len(faces))
