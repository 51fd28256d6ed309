#!/usr/bin/env python3
# Writes vase.gltf: a lathed vase (surface of revolution about +y, 0.8 tall, base at y = 0) as glTF 2.0
# with positions, normals, texture coordinates, 16-bit indices and one metallic-roughness material, its
# buffer embedded as a data URI; and its base-colour texture vase_glaze.png (64 x 64, sRGB: blue glaze
# with white bands and a wave). Regenerate with: python3 scenes/assets/make_vase.py (from anywhere).
import base64, json, math, os, struct, zlib

profile = [(0.00, 0.0), (0.18, 0.0), (0.22, 0.06), (0.26, 0.2), (0.25, 0.35), (0.17, 0.52), (0.11, 0.62),
           (0.10, 0.7), (0.14, 0.78), (0.15, 0.8)]  # (radius, height)
segments = 32
positions, normals, texcoords, indices = [], [], [], []
for j, (r, y) in enumerate(profile):
    # the profile's normal: perpendicular to the neighbouring segment, outward
    r0, y0 = profile[max(j - 1, 0)]
    r1, y1 = profile[min(j + 1, len(profile) - 1)]
    dr, dy = r1 - r0, y1 - y0
    nr, ny = dy, -dr
    length = math.hypot(nr, ny) or 1.0
    nr, ny = nr / length, ny / length
    for i in range(segments + 1):
        a = 2 * math.pi * i / segments
        positions += [r * math.sin(a), y, r * math.cos(a)]
        normals += [nr * math.sin(a), ny, nr * math.cos(a)]
        texcoords += [i / segments, 1.0 - j / (len(profile) - 1)]  # the image's top row at the rim
row = segments + 1
for j in range(len(profile) - 1):
    for i in range(segments):
        a, b, c, d = j * row + i, j * row + i + 1, (j + 1) * row + i, (j + 1) * row + i + 1
        indices += [a, b, c, b, d, c]  # counter-clockwise seen from outside
count = len(positions) // 3
blob = struct.pack('<%df' % len(positions), *positions) + struct.pack('<%df' % len(normals), *normals)
toffset = len(blob)
blob += struct.pack('<%df' % len(texcoords), *texcoords)
ioffset = len(blob)
blob += struct.pack('<%dH' % len(indices), *indices)
lo = [min(positions[k::3]) for k in range(3)]
hi = [max(positions[k::3]) for k in range(3)]
gltf = {
    "asset": {"version": "2.0", "generator": "btfx scenes/assets/make_vase.py"},
    "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": "vase"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 3}, "indices": 2, "material": 0}]}],
    "materials": [{"name": "glazed blue", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 1.0, 1.0, 1.0],
                                                                    "baseColorTexture": {"index": 0},
                                                                    "metallicFactor": 0.0, "roughnessFactor": 0.25}}],
    "textures": [{"source": 0}],
    "images": [{"uri": "vase_glaze.png"}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3", "min": lo, "max": hi},
        {"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
        {"bufferView": 3, "componentType": 5126, "count": count, "type": "VEC2"}],
    "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": count * 12, "target": 34962},
        {"buffer": 0, "byteOffset": count * 12, "byteLength": count * 12, "target": 34962},
        {"buffer": 0, "byteOffset": ioffset, "byteLength": len(indices) * 2, "target": 34963},
        {"buffer": 0, "byteOffset": toffset, "byteLength": count * 8, "target": 34962}],
    "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
}
here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "vase.gltf"), "w") as f:
    json.dump(gltf, f, indent=1)

# The glaze: 8-bit sRGB RGB, rows top (the rim, v = 0) to bottom.
side = 64
rows = b""
for y in range(side):
    row = b"\x00"  # PNG filter: none
    for x in range(side):
        wave = 0.5 + 0.5 * math.sin(2 * math.pi * (x / side * 4 + y / side * 1.5))
        band = (y // 8) % 2 == 1 and abs(y % 8 - 3.5) < 2.5 * wave + 0.5
        rgb = (235, 232, 222) if band else (int(30 + 40 * wave), int(80 + 40 * wave), int(170 + 30 * wave))
        row += bytes(rgb)
    rows += row
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", side, side, 8, 2, 0, 0, 0)) + \
      chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b"")
with open(os.path.join(here, "vase_glaze.png"), "wb") as f:
    f.write(png)
