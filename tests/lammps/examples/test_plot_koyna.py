"""dsph_analysis.plot_koyna draws its figures from a short Koyna run
(examples/koyna/koyna.in at dx = 2 m: 0.05 s settling, 0.12 s shaking, no
images), in a temporary copy of examples/koyna, with Debian's python3 and
matplotlib, as README command 1 runs it.

Checks: the six figures it lists (fig2 to fig7) are written, each a PNG
that matplotlib reads back, larger than 4 kB, not of one colour and with
more than 50 colours (a blank or failed plot has a handful); the frame
figures have one panel per instant of the run they show: fig2 the four
early instants 0.02 to 0.08 s, fig3 and fig6 the paper's instants up to the
end of the run, 0.10 s only, so fig2 is wider than fig3; fig3 has three rows
(stress, stress on the paper's 0-12.5 GPa scale, damage), fig6 one. A run without the series file stops with an
error instead of drawing empty figures.

The run's binary dump (koyna.in's default, k.bin) read by
dsph_analysis.koyna_metrics.read_dump gives the frames of the same run's
text dump (-var dump_format text, k.dump, written with %.5g): the same steps
and atom IDs, every value within the text's 5 significant digits."""

import os
import subprocess
import sys

import numpy as np

from lmprun import run, check, fail, example_copy, SOURCE_DIR

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
except ImportError:
    fail("matplotlib is not installed for {} (tools/setup-deps.sh installs it)".format(sys.executable))

# README command 1 runs PYTHONPATH=../../python python3 -m dsph_analysis.plot_koyna;
# this copy of examples/koyna has no python/ two levels up: the source tree's
PLOT = [sys.executable, "-m", "dsph_analysis.plot_koyna"]
ENV = dict(os.environ, PYTHONPATH=os.path.join(SOURCE_DIR, "python"))
HERE = example_copy("koyna")
SHORT = {"dx": 2.0, "tsettle": 0.05, "tend": 0.12, "img_every": 0}
run(os.path.join(HERE, "koyna.in"), cwd=HERE, variables=dict(SHORT, tag="k"))
for f in ("k_series.dat", "k.bin", "k_spectrum.dat"):
    check(os.path.getsize(os.path.join(HERE, f)) > 0, "the run wrote {}".format(f))

from dsph_analysis.koyna_metrics import read_dump  # noqa: E402
run(os.path.join(HERE, "koyna.in"), cwd=HERE, variables=dict(SHORT, tag="t", dump_format="text"))
binary = list(read_dump(os.path.join(HERE, "k.bin")))
text = list(read_dump(os.path.join(HERE, "t.dump")))
worst = 0.0
for (sb, fb), (st, ft) in zip(binary, text):
    check(sb == st and np.array_equal(fb["id"], ft["id"]) and sorted(fb) == sorted(ft),
          "binary and text frame at step {}: same step, IDs and columns".format(sb))
    for c in ft:
        worst = max(worst, float(np.max(np.abs(fb[c] - ft[c]) / np.maximum(np.abs(fb[c]), 1e-30))))
check(len(binary) == len(text) > 10 and worst <= 5e-5,
      "binary dump read back as the text dump: {} frames, largest relative difference {:.2e} "
      "(%.5g rounds to 5e-5)".format(len(binary), worst))

out = os.path.join(HERE, "figures")
os.makedirs(out)
p = subprocess.run(PLOT + ["k", "--outdir", out], cwd=HERE, env=ENV, stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, universal_newlines=True, timeout=600)
check(p.returncode == 0, "plot_koyna k --outdir figures ran", p.stdout)

NAMES = ("fig2_early_waves", "fig3_fracture", "fig4_damage", "fig5_kinetic", "fig6_velocity", "fig7_elastic")
written = sorted(l.split("wrote", 1)[1].strip() for l in p.stdout.splitlines() if "plot_koyna: wrote" in l)
expected = sorted(os.path.join(out, "k_{}.png".format(n)) for n in NAMES)
check(written == expected, "it lists the six figures it wrote: {}".format(
    ", ".join(os.path.basename(w) for w in written)), p.stdout)
shape = {}
for n in NAMES:
    path = os.path.join(out, "k_{}.png".format(n))
    size = os.path.getsize(path) if os.path.exists(path) else 0
    img = mpimg.imread(path)[:, :, :3] if size else None
    ncol = len(np.unique((img.reshape(-1, 3) * 255).round().astype(int), axis=0)) if size else 0
    check(size > 4000 and img.std() > 0.01 and ncol > 50,
          "{}: {} bytes, {} x {} pixels, {} colours, pixel spread {:.3f}".format(
              n, size, img.shape[1] if size else 0, img.shape[0] if size else 0, ncol,
              img.std() if size else 0.0))
    shape[n] = img.shape
check(shape["fig2_early_waves"][1] > 1.5 * shape["fig3_fracture"][1],
      "fig2 (4 early instants) is wider than fig3 (one instant, 0.10 s): {} vs {} pixels".format(
          shape["fig2_early_waves"][1], shape["fig3_fracture"][1]))
check(shape["fig3_fracture"][1] == shape["fig6_velocity"][1] and
      shape["fig3_fracture"][0] > 2.5 * shape["fig6_velocity"][0],
      "fig3 (three rows: stress, paper's scale, damage) is as wide as fig6 (velocity row) and more "
      "than 2.5x as tall: {} vs {} pixels".format(
          shape["fig3_fracture"][0], shape["fig6_velocity"][0]))

os.remove(os.path.join(HERE, "k_series.dat"))
p = subprocess.run(PLOT + ["k", "--outdir", out], cwd=HERE, env=ENV, stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, universal_newlines=True, timeout=600)
check(p.returncode != 0 and "k_series.dat" in p.stdout,
      "without k_series.dat it stops naming the file (exit {})".format(p.returncode), p.stdout)
