#!/usr/bin/env python3
# Writes vase.gltf: a lathed vase (surface of revolution about +y, 0.8 tall, base at y = 0) as glTF 2.0
# with positions, normals, 16-bit indices and one metallic-roughness material, its buffer embedded as a
# data URI. Regenerate with: python3 scenes/assets/make_vase.py (from anywhere).
import base64, json, math, os, struct

profile = [(0.00, 0.0), (0.18, 0.0), (0.22, 0.06), (0.26, 0.2), (0.25, 0.35), (0.17, 0.52), (0.11, 0.62),
           (0.10, 0.7), (0.14, 0.78), (0.15, 0.8)]  # (radius, height)
segments = 32
positions, normals, indices = [], [], []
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
row = segments + 1
for j in range(len(profile) - 1):
    for i in range(segments):
        a, b, c, d = j * row + i, j * row + i + 1, (j + 1) * row + i, (j + 1) * row + i + 1
        indices += [a, b, c, b, d, c]  # counter-clockwise seen from outside
count = len(positions) // 3
blob = struct.pack('<%df' % len(positions), *positions) + struct.pack('<%df' % len(normals), *normals)
ioffset = len(blob)
blob += struct.pack('<%dH' % len(indices), *indices)
lo = [min(positions[k::3]) for k in range(3)]
hi = [max(positions[k::3]) for k in range(3)]
gltf = {
    "asset": {"version": "2.0", "generator": "btfx scenes/assets/make_vase.py"},
    "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": "vase"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
    "materials": [{"name": "glazed blue", "pbrMetallicRoughness": {"baseColorFactor": [0.12, 0.32, 0.7, 1.0],
                                                                    "metallicFactor": 0.0, "roughnessFactor": 0.25}}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3", "min": lo, "max": hi},
        {"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5123, "count": len(indices), "type": "SCALAR"}],
    "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": count * 12, "target": 34962},
        {"buffer": 0, "byteOffset": count * 12, "byteLength": count * 12, "target": 34962},
        {"buffer": 0, "byteOffset": ioffset, "byteLength": len(indices) * 2, "target": 34963}],
    "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
}
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "vase.gltf"), "w") as f:
    json.dump(gltf, f, indent=1)
