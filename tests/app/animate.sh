#!/usr/bin/env bash
# rainslide animate and --vtk from the command line: the GIF's frames counted by walking its
# blocks in Python, the VTK files read with Python's xml.etree (independent of our writer),
# the mp4 path with and without ffmpeg, and the errors. Usage: animate.sh RAINSLIDE
set -uo pipefail
bin=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
command -v python3 >/dev/null || { echo "python3 missing (tools/install-deps.sh installs it)"; exit 77; }
command -v gnuplot >/dev/null || { echo "gnuplot missing (tools/install-deps.sh installs it)"; exit 77; }
WORK=$(mktemp -d)
socket=rainslide-animate-$$  # a private tmux server for the G check: never the user's sessions
trap 'tmux -L "$socket" kill-server >/dev/null 2>&1; rm -rf "$WORK"' EXIT
cd "$WORK" || exit 1
source "$here/expect.sh"

small="--set grid_nx=8 --set grid_ny=8 --set slope_length=20 --set slope_width=8 --set rain_rate=0.2
       --set slope_angle=34 --set friction_spread=0.3 --set infiltration_lag=0"
# shellcheck disable=SC2086
expect 0 "" -- "$bin" run sim1 --until 3 --out r $small --frames 1 --frames-during-events 0.25 --vtk --quiet

# Python reads the files on its own: frames.xyz's Time= per frame, a GIF's image descriptors.
cat > check.py <<'EOF'
import sys, re, xml.etree.ElementTree as ET

def frames(path):
    out = []
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return out
            n = int(line)
            comment = f.readline()
            t = float(re.search(r" Time=(\S+)", comment).group(1))
            ids = [int(f.readline().split()[1]) for _ in range(n)]
            out.append((t, ids))

def gif(path):
    b = open(path, "rb").read()
    assert b[:6] == b"GIF89a", "not GIF89a"
    i = 13
    if b[10] & 0x80:
        i += 3 * (1 << ((b[10] & 7) + 1))
    images, loop = 0, False
    def sub_blocks(i):
        while b[i]:
            i += 1 + b[i]
        return i + 1
    while b[i] != 0x3B:
        if b[i] == 0x21:
            if b[i + 1] == 0xFF and b[i + 3:i + 14] == b"NETSCAPE2.0":
                loop = True
            i = sub_blocks(i + 2)
        elif b[i] == 0x2C:
            images += 1
            packed = b[i + 9]
            i += 10
            if packed & 0x80:
                i += 3 * (1 << ((packed & 7) + 1))
            i = sub_blocks(i + 1)
        else:
            raise SystemExit("unexpected block %#x" % b[i])
    assert loop, "no NETSCAPE2.0 loop extension"
    return images

def lzw(data, min_size, npix):
    clear, end = 1 << min_size, (1 << min_size) + 1
    size = min_size + 1
    table = [[i] for i in range(clear)] + [[], []]
    out, prev, bits, nbits, pos = [], None, 0, 0, 0
    while len(out) < npix:
        while nbits < size:
            bits |= data[pos] << nbits
            pos += 1
            nbits += 8
        code = bits & ((1 << size) - 1)
        bits >>= size
        nbits -= size
        if code == clear:
            size, table, prev = min_size + 1, [[i] for i in range(clear)] + [[], []], None
            continue
        if code == end:
            break
        if prev is None:
            entry = table[code]
        elif code < len(table):
            entry = table[code]
            table.append(prev + entry[:1])
        else:
            entry = prev + prev[:1]
            table.append(entry)
        out += entry
        prev = entry
        if len(table) == (1 << size) and size < 12:
            size += 1
    return out

def first_frame(path):  # (width, height, rgb rows) of the GIF's first image
    b = open(path, "rb").read()
    w, h = b[6] | b[7] << 8, b[8] | b[9] << 8
    i, palette = 13, []
    if b[10] & 0x80:
        n = 1 << ((b[10] & 7) + 1)
        palette = [tuple(b[13 + 3 * k:16 + 3 * k]) for k in range(n)]
        i += 3 * n
    while True:
        if b[i] == 0x21:
            i += 2
            while b[i]:
                i += 1 + b[i]
            i += 1
        elif b[i] == 0x2C:
            left, top = b[i + 1] | b[i + 2] << 8, b[i + 3] | b[i + 4] << 8
            iw, ih = b[i + 5] | b[i + 6] << 8, b[i + 7] | b[i + 8] << 8
            packed = b[i + 9]
            i += 10
            if packed & 0x80:
                n = 1 << ((packed & 7) + 1)
                palette = [tuple(b[i + 3 * k:i + 3 + 3 * k]) for k in range(n)]
                i += 3 * n
            min_size = b[i]
            i += 1
            data = bytearray()
            while b[i]:
                data += b[i + 1:i + 1 + b[i]]
                i += 1 + b[i]
            assert not packed & 0x40, "interlaced"
            idx = lzw(data, min_size, iw * ih)
            img = [[(255, 255, 255)] * w for _ in range(h)]
            for y in range(ih):
                for x in range(iw):
                    img[top + y][left + x] = palette[idx[y * iw + x]]
            return w, h, img
        else:
            raise SystemExit("block %#x" % b[i])

what = sys.argv[1]
if what == "gif":  # gif FILE XYZ FROM TO: one image per frame with FROM <= Time <= TO
    lo, hi = float(sys.argv[4]), float(sys.argv[5])
    want = sum(1 for t, _ in frames(sys.argv[3]) if lo <= t <= hi)
    got = gif(sys.argv[2])
    assert got == want and want > 0, "GIF has %d frames, frames.xyz %d in range" % (got, want)
elif what == "dat":  # dat DAT XYZ FROM: block 1 is the first frame with Time >= FROM
    first = next(ids for t, ids in frames(sys.argv[3]) if t >= float(sys.argv[4]))
    rows, block = [], []
    for line in open(sys.argv[2]):
        if line.startswith("#"):
            continue
        if not line.strip():
            if block:
                break
            continue
        block.append(line.split())
    assert [int(r[5]) for r in block] == first, "block 1 is not the first frame in range"
elif what == "pixels":  # pixels GIF XYZ: each resting disc of frame 1 where its particle is
    # The slope's dashed outline (#606060) gives the map's pixels of [0, L] x [0, W]; each
    # particle's disc (resting: #af875f, the live view's colour 137) must be centred on its
    # position, y growing downwards as on the live map.
    with open(sys.argv[3]) as f:
        n = int(f.readline())
        lattice = re.search(r'Lattice="([^"]+)"', f.readline()).group(1).split()
        length, width = float(lattice[0]), float(lattice[4])
        points = [tuple(map(float, f.readline().split()[2:4])) for _ in range(n)]
    w, h, img = first_frame(sys.argv[2])
    outline = [(x, y) for y in range(h) for x in range(w) if img[y][x] == (0x60, 0x60, 0x60)]
    x0, x1 = min(x for x, _ in outline), max(x for x, _ in outline)
    y0, y1 = min(y for _, y in outline), max(y for _, y in outline)
    disc = [(x, y) for y in range(y0 + 1, y1) for x in range(x0 + 1, x1) if img[y][x] == (0xaf, 0x87, 0x5f)]
    for px, py in points:  # the disc pixels nearest each particle's expected place
        ex, ey = x0 + px / length * (x1 - x0), y0 + py / width * (y1 - y0)
        blob = [(x, y) for x, y in disc if abs(x - ex) < 30 and abs(y - ey) < 30]
        assert blob, "no disc near (%g, %g)" % (px, py)
        cx = sum(x for x, _ in blob) / len(blob)
        cy = sum(y for _, y in blob) / len(blob)
        wx, wy = (cx - x0) / (x1 - x0) * length, (cy - y0) / (y1 - y0) * width
        assert abs(wx - px) < 0.15 and abs(wy - py) < 0.15, "disc of (%g, %g) drawn at (%.2f, %.2f)" % (px, py, wx, wy)
elif what == "vtk":  # vtk DIR: frames.pvd lists every frame with increasing times, ids match
    d = sys.argv[2]
    xyz = frames(d + "/frames.xyz")
    sets = ET.parse(d + "/frames.pvd").getroot().find("Collection").findall("DataSet")
    assert len(sets) == len(xyz), "%d DataSets, %d frames" % (len(sets), len(xyz))
    times = [float(s.get("timestep")) for s in sets]
    assert all(a < b for a, b in zip(times, times[1:])), "times not increasing"
    for s, (t, ids) in zip(sets, xyz):
        root = ET.parse(d + "/" + s.get("file")).getroot()
        assert root.get("type") == "PolyData"
        piece = root.find("PolyData/Piece")
        assert int(piece.get("NumberOfPoints")) == len(ids)
        arrays = {a.get("Name"): a.text.split() for a in piece.iter("DataArray")}
        assert [int(v) for v in arrays["id"]] == ids, s.get("file") + ": ids differ"
        for name in ("velocity", "mass", "water", "status", "factor_of_safety"):
            assert name in arrays, name + " missing"
        assert abs(float(s.get("timestep")) - t) < 1e-9
EOF

expect 0 "wrote r/plots/animation.gif" -- "$bin" animate r
check "the GIF has a frame per frame of frames.xyz" -- python3 check.py gif r/plots/animation.gif r/frames.xyz -1e9 1e9
check "animation.gp re-renders it" -- bash -c 'cd r/plots && rm animation.gif && gnuplot animation.gp 2>/dev/null && test -s animation.gif'
expect 0 "wrote" -- "$bin" animate r --from 2 --to 3 --fps 5 --view water --out clip
check "--from/--to on the dynamics clock: only the frames in range" -- python3 check.py gif clip/animation_water.gif r/frames.xyz 2 3
check "the first frame drawn is frames.xyz's first at or after --from" -- python3 check.py dat clip/animation_water.dat r/frames.xyz 2
check "--fps 5: 20/100 s a frame" -- grep -q "delay = 20 " clip/animation_water.gp
expect 0 "wrote" -- "$bin" animate r --view fs
expect 2 "view" -- "$bin" animate r --view density
expect 2 "none of its" -- "$bin" animate r --from 1000
expect 2 "not be after" -- "$bin" animate r --from 3 --to 2
# Pixels: two resting particles of a hand-written frame, decoded from the GIF's first image.
mkdir hand
printf '2\nLattice="20 0 0 0 8 0 0 0 1" Properties=species:S:1:id:I:1:pos:R:3:velo:R:3:moving:I:1 Time=0 rain_time=0\nP 0 2 1 0 0 0 0 0\nP 1 15 6 0 0 0 0 0\n' > hand/frames.xyz
expect 0 "wrote" -- "$bin" animate hand
check "frame 1's discs are where frames.xyz puts them (x downslope, y downwards)" -- python3 check.py pixels hand/plots/animation.gif hand/frames.xyz
# frames written without the safety property (an older rainslide): no fs view, said so
sed '/^P /s/ [^ ]*$//; s/:safety:R:1//' r/frames.xyz > old.xyz && mkdir old && cp r/run.json old/ && mv old.xyz old/frames.xyz
expect 2 "no safety property" -- "$bin" animate old --view fs
mkdir norun
expect 5 "frames.xyz: cannot open" -- "$bin" animate norun
check "--vtk: frames.pvd lists every .vtp, times increasing, ids as in frames.xyz" -- python3 check.py vtk r
# shellcheck disable=SC2086
expect 2 "give --frames" -- "$bin" run sim1 --until 1 --out v $small --vtk --quiet

# mp4: a clear message without ffmpeg, before any work; with one, the PNG frames go to it.
mkdir -p tools
ln -s "$(command -v gnuplot)" tools/gnuplot
expect 1 "needs ffmpeg" -- env PATH="$WORK/tools" "$bin" animate r --format mp4 --out mp4
check "nothing written without ffmpeg" -- test ! -e mp4
printf '#!/bin/sh\nfor a; do last=$a; done\ntest -f animation-0001.png && echo fake > "$last"\n' > tools/ffmpeg
chmod +x tools/ffmpeg
expect 0 "wrote mp4/animation.mp4" -- env PATH="$WORK/tools" "$bin" animate r --format mp4 --out mp4
check "the PNG frames are removed once encoded" -- bash -c '! ls mp4/*.png 2>/dev/null'

# G in the live view (tmux, a private server): the last seconds of the map as a GIF in the run
# folder, its path in the log.
if command -v tmux >/dev/null; then
  # shellcheck disable=SC2086
  tmux -L "$socket" new-session -d -s v -x 120 -y 40 "$bin sim1 --out $WORK/live $small"
  sleep 1.5  # a second and more of frames in the view's ring
  tmux -L "$socket" send-keys -t v G
  for ((i = 0; i < 100; i++)); do grep -q "saved .*clip_step" live/log.txt 2>/dev/null && break; sleep 0.1; done
  tmux -L "$socket" send-keys -t v q
  sleep 0.3
  tmux -L "$socket" kill-server >/dev/null 2>&1 || true
  clip=$(ls live/clip_step*.gif 2>/dev/null | head -n 1)
  check "G: the log names the GIF it saved" -- grep -q "saved $WORK/$clip" live/log.txt
  check "G: an animated GIF with a frame per frame of its .gp" -- python3 -c "
import sys, re
sys.argv = ['', 'x']
exec(open('check.py').read().split('what = sys.argv[1]')[0])
want = int(re.search(r'last = (\d+)', open('${clip%.gif}.gp').read()).group(1))
assert gif('$clip') == want > 1, 'frames differ'"
else
  echo "note: tmux missing, G not tested"
fi

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
