#!/usr/bin/env bash
# The painted texture printed inside the pattern pieces (patterns op, print_texture). A blue
# sphere of radius 30 with a red square 30 mm wide on its front, cut along its outline into front
# and back: with print_texture the PDF (rendered by poppler's pdftoppm), the PNG and the SVG show
# pure red inside the front piece — about the square's area, ~900 mm² (2.83 px/mm at 72 dpi:
# ~7,000 px) — and pure blue over the rest (two hemispheres ~2·5,650 mm²); without it the pieces
# are only the pale fabric fill (neither pure red nor pure blue anywhere).
set -euo pipefail
cli=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
for tex in true false; do
cat > "$out/tex_$tex.json" <<JSON
{"easytoy_recipe": 1, "steps": [
  {"op": "view", "preset": "front"},
  {"op": "primitive", "id": "ball", "shape": "sphere", "size": [60, 60, 60], "edge_mm": 3, "color": "#0000ff"},
  {"op": "fill", "region": [[-15,-15],[15,-15],[15,15],[-15,15]], "color": "#ff0000"},
  {"op": "seam", "outline": "ball"},
  {"op": "patterns", "print_texture": $tex},
  {"op": "export", "path": "ball_$tex.pdf"},
  {"op": "export", "path": "ball_$tex.png"},
  {"op": "export", "path": "ball_$tex.svg"},
  {"op": "save", "path": "ball_$tex.etoy"}
]}
JSON
"$cli" run "$out/tex_$tex.json" --out "$out" > "$out/log_$tex.txt"
pdftoppm -r 72 "$out/ball_$tex.pdf" "$out/page_$tex"
done
python3 - "$out" <<'PY'
import glob, sys, zlib, struct
out = sys.argv[1]
def ppm_pixels(path):
    data = open(path, "rb").read()
    # P6 header: magic, width, height, maxval, each followed by whitespace.
    parts = data.split(maxsplit=4)
    assert parts[0] == b"P6", path
    w, h = int(parts[1]), int(parts[2])
    px = parts[4][: w * h * 3]
    return [px[i:i + 3] for i in range(0, len(px), 3)]
def png_pixels(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w, h, ctype = 8, b"", 0, 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR": w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
        if kind == b"IDAT": idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    bpp = 4 if ctype == 6 else 3
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line)); prev = line
    return [r[i:i + 3] for r in rows for i in range(0, stride, bpp)]
def count(pixels):
    red = sum(1 for p in pixels if p[0] > 200 and p[1] < 60 and p[2] < 60)
    blue = sum(1 for p in pixels if p[2] > 200 and p[0] < 60 and p[1] < 60)
    return red, blue
for tex in ("true", "false"):
    pdf = [0, 0]
    for page in sorted(glob.glob(f"{out}/page_{tex}*.ppm")):
        r, b = count(ppm_pixels(page)); pdf[0] += r; pdf[1] += b
    png = count(png_pixels(f"{out}/ball_{tex}.png"))  # 4 px/mm: 16 px per mm²
    svg = open(f"{out}/ball_{tex}.svg").read()
    print(tex, "pdf red/blue px", pdf, "png red/blue px", png)
    if tex == "true":
        assert 0.5 * 7000 < pdf[0] < 2 * 7000, pdf          # the red square, on one piece
        assert pdf[1] > 2 * 5650 * 8 * 0.6, pdf              # the rest of both hemispheres
        assert 0.5 * 900 * 16 < png[0] < 2 * 900 * 16, png
        assert png[1] > 2 * 5650 * 16 * 0.6, png
        assert 'class="texture"' in svg and 'fill="#ff0000"' in svg and 'fill="#0000ff"' in svg
    else:
        assert pdf == [0, 0] and png == (0, 0), (pdf, png)
        assert 'class="texture"' not in svg
print("pattern texture ok")
PY
# Saved with the project (document.json in the zip).
python3 - "$out/ball_true.etoy" <<'PY'
import json, sys, zipfile
doc = json.loads(zipfile.ZipFile(sys.argv[1]).read("document.json"))
assert doc["patterns"]["print_texture"] is True, doc.get("patterns")
PY
