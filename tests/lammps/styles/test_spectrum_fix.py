"""fix dsph/spectrum in an ordinary LAMMPS run (one atom, fix nve, no SPH):

- pure sines given as equal-style variables put their top peak within one
  frequency bin of the true frequency, on a bin and half a bin off it, in the
  file and in f_ID[...]; the file has the documented header and columns and
  its frequency step is 1/(n dt);
- c_ID[I] and f_ID[I] values and wildcards are accepted;
- the record continues over runs (default append yes); with a changed
  timestep between runs it is sampled unevenly, resampled, and the peak is
  still found; append no starts afresh in every run; so does a `run N every
  M` with append no in every chunk, while the default keeps one record;
  `run 0` adds nothing and prints nothing;
- two MPI ranks report the same peaks;
- too short a run warns and writes no file;
- bad arguments stop with errors that name the command;
- in the SPH example (examples/spectrum) the peaks of a standing P-wave are
  at c_L / lambda and twice that, c_L from the materials file, within the
  stated SPH dispersion."""

import os
import tempfile
from lmprun import run, check, fail, verify_lines, SOURCE_DIR
from dsph_inputs import material

HEAD = """units lj
atom_style atomic
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
mass 1 1.0
fix nve all nve
thermo 1000
"""

DT, NSTEPS = 0.01, 1000
NS = NSTEPS + 1                 # samples (step 0 included)
DF = 1.0 / (NS * DT)            # frequency step of the periodogram
F_ON = 30 * DF                  # exactly on bin 30
F_OFF = 73.5 * DF               # half a bin off


def read_spectrum(path):
    header, rows = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                header.append(line)
            elif line.strip():
                rows.append([float(x) for x in line.split()])
    return header, rows


def verify(out, name):
    for line in out.splitlines():
        if line.startswith("VERIFY " + name + " "):
            return {k: float(v) for k, v in (t.split("=") for t in line.split()[2:])}
    fail("no VERIFY " + name + " line", out)


# --- pure sines, on and off a bin ------------------------------------------
tmp = tempfile.mkdtemp(prefix="dsph_spectrum_")
script = HEAD + """
timestep {dt}
variable s1 equal sin(2*PI*{f1}*time)
variable s2 equal 0.5*cos(2*PI*{f2}*time)+0.3
compute c all reduce sum vx
fix av all ave/time 1 1 1 v_s1 v_s2
fix sp all dsph/spectrum 1 psd.dat v_s1 v_s2 f_av[2] c_thermo_temp npeaks 3
fix sw all dsph/spectrum 2 psd_wild.dat f_av[*] window rect detrend linear npeaks 1
run {n}
print "VERIFY peaks f1=$(f_sp[1]) p1=$(f_sp[2]) f2=$(f_sp[7]) f3=$(f_sp[13]) n=$(f_sp[25]) df=$(f_sp[26]) w1=$(f_sw[1]) w2=$(f_sw[3]) wn=$(f_sw[5])"
""".format(dt=DT, f1=F_ON, f2=F_OFF, n=NSTEPS)
out = run(script, cwd=tmp)
v = verify(out, "peaks")
check(v["n"] == NS, "{} samples over {} steps with N = 1".format(int(v["n"]), NSTEPS))
check(abs(v["df"] - DF) < 1e-12 * DF, "frequency step 1/(n dt) = {:.6g}".format(v["df"]))
check(abs(v["f1"] - F_ON) < DF, "on-bin sine at {:.6g}: top peak {:.6g} (error {:.3f} bins)".format(
    F_ON, v["f1"], abs(v["f1"] - F_ON) / DF))
check(abs(v["f2"] - F_OFF) < DF, "off-bin sine at {:.6g}: top peak {:.6g} (error {:.3f} bins)".format(
    F_OFF, v["f2"], abs(v["f2"] - F_OFF) / DF))
check(abs(v["f3"] - F_OFF) < DF, "f_ID[I] value (fix ave/time of the same sine) has the same peak ({:.6g})".format(v["f3"]))
check(v["p1"] > 0, "peak power reported ({:.4g})".format(v["p1"]))
check(abs(v["w1"] - F_ON) < 2 * 1.0 / (501 * 2 * DT) and abs(v["w2"] - F_OFF) < 2 * 1.0 / (501 * 2 * DT),
      "wildcard f_av[*] expands to both values (peaks {:.6g}, {:.6g}; rect window, linear detrend)".format(v["w1"], v["w2"]))
check(v["wn"] == 501, "N = 2 samples every other step ({} samples)".format(int(v["wn"])))
check("Fix dsph/spectrum sp: 1001 samples" in out and "v_s1 peak 1: frequency" in out,
      "peaks listed in the log", out)

header, rows = read_spectrum(os.path.join(tmp, "psd.dat"))
check(any("window hann, detrend mean" in h for h in header), "header names window and detrend")
check(header[-1].split() == ["#", "freq", "v_s1", "v_s2", "f_av[2]", "c_thermo_temp"], "column header lists the values")
check(len(rows) == NS // 2 + 1 and all(len(r) == 5 for r in rows),
      "{} rows of frequency + 4 PSD columns".format(len(rows)))
check(abs(rows[1][0] - DF) < 1e-9 * DF and rows[0][0] == 0.0, "frequency column starts 0, df")
kmax = max(range(1, len(rows)), key=lambda k: rows[k][1])
check(kmax == round(F_ON / DF), "largest PSD of v_s1 in bin {} of the file, the sine's (got {})".format(round(F_ON / DF), kmax))
kmax = max(range(1, len(rows)), key=lambda k: rows[k][2])
check(abs(rows[kmax][0] - F_OFF) <= DF, "largest PSD of v_s2 next to {:.6g} (bin {})".format(F_OFF, kmax))
check(all(r[4] == 0.0 for r in rows), "constant value (temperature 0) has zero PSD")
# Parseval: sum psd df = variance (Hann, mean removed) ~ A^2/2
power = sum(r[1] for r in rows) * DF
check(abs(power - 0.5) < 0.01, "integrated PSD of the unit sine ~ 1/2 ({:.4f})".format(power))

# --- unequal sampling intervals (append yes across a timestep change) -----
script = HEAD + """
timestep 0.01
variable s equal sin(2*PI*3.0*time)
fix sp all dsph/spectrum 1 psd.dat v_s
fix fresh all dsph/spectrum 1 fresh.dat v_s append no
run 500
timestep 0.02
run 250
print "VERIFY uneven f=$(f_sp[1]) n=$(f_sp[11]) fn=$(f_fresh[11])"
"""
tmp2 = tempfile.mkdtemp(prefix="dsph_spectrum_")
out = run(script, cwd=tmp2)
v = verify(out, "uneven")
check(v["n"] == 751, "default append yes: one record over both runs ({} samples)".format(int(v["n"])))
check(v["fn"] == 251, "append no: the second run starts a fresh record ({} samples)".format(int(v["fn"])))
df = 1.0 / 10.0
check(abs(v["f"] - 3.0) < df, "resampled record: peak {:.6g} within a bin ({:.3g}) of 3".format(v["f"], df))
header, _ = read_spectrum(os.path.join(tmp2, "psd.dat"))
check(any("resampled" in h for h in header), "header says the record was resampled")
check("varying intervals, resampled" in out, "log says the record was resampled", out)

# --- run every: chunks continue the record (default) or not (append no) ---
script = HEAD + """
timestep 0.01
variable s equal sin(2*PI*3.0*time)
fix sp all dsph/spectrum 1 psd.dat v_s
fix ch all dsph/spectrum 1 chunk.dat v_s append no
run 0
run 100 every 50 "print 'chunk done'"
print "VERIFY every n=$(f_sp[11]) nc=$(f_ch[11])"
"""
out = run(script, cwd=tempfile.mkdtemp(prefix="dsph_spectrum_"))
v = verify(out, "every")
check(v["n"] == 101 and v["nc"] == 51, "run 100 every 50: one record of {} samples by default, {} with append no".format(
    int(v["n"]), int(v["nc"])))
check(out.count("Fix dsph/spectrum sp:") == 2, "run 0 reports nothing, each chunk reports once", out)

# --- two MPI ranks ----------------------------------------------------------
script = HEAD + """
timestep 0.01
variable s equal sin(2*PI*{f}*time)
fix sp all dsph/spectrum 1 psd.dat v_s
run 1000
print "VERIFY mpi f=$(f_sp[1]) p=$(f_sp[2])"
""".format(f=F_OFF)
v1 = verify(run(script), "mpi")
v2 = verify(run(script, np=2), "mpi")
check(v1 == v2, "np=2 reports the serial peak ({} vs {})".format(v2, v1))

# --- too short a run ------------------------------------------------------
tmp3 = tempfile.mkdtemp(prefix="dsph_spectrum_")
out = run(HEAD + "variable s equal sin(time)\nfix sp all dsph/spectrum 1 short.dat v_s\nrun 10\n"
          "print \"VERIFY short n=$(f_sp[11])\"\n", cwd=tmp3)
check("WARNING: Fix dsph/spectrum sp: only 11 samples collected (at least 16 needed): no spectrum written to short.dat" in out,
      "a run of 11 samples warns", out)
check(not os.path.exists(os.path.join(tmp3, "short.dat")), "and writes no file")
check(verify(out, "short")["n"] == 0, "and reports no peaks")

# --- a non-finite sample: warning and a nan column, the other values go on -
tmp5 = tempfile.mkdtemp(prefix="dsph_spectrum_")
out = run(HEAD + """timestep 0.01
variable big equal 1e200*(step>50)
variable bad equal v_big*v_big
variable s equal sin(2*PI*3*time)
fix sp all dsph/spectrum 1 c_inf.dat v_s v_bad
run 100
print "VERIFY inf f=$(f_sp[1]) g=$(f_sp[11])"
""", cwd=tmp5)
check("WARNING: Fix dsph/spectrum sp: no spectrum of v_bad: power_spectral_density: non-finite sample 51" in out,
      "overflowing value warns with the sample index", out)
v = verify(out, "inf")
check(abs(v["f"] - 3.0) < 1.0 / 1.01 and v["g"] == 0.0, "the finite value still gets its peak, the other none")
header, rows = read_spectrum(os.path.join(tmp5, "c_inf.dat"))
check(all(r[2] != r[2] for r in rows), "its column is nan (file name c_... accepted: no such compute)")

# --- errors -----------------------------------------------------------------
V = "variable s equal sin(time)\nvariable a atom x\n"
cases = [
    ("too few arguments", "fix sp all dsph/spectrum 10 out.dat\n", "Illegal fix dsph/spectrum command: expected fix ID group dsph/spectrum N file value1"),
    ("N not positive", "fix sp all dsph/spectrum 0 out.dat v_s\n", "Fix dsph/spectrum: sampling interval N must be > 0 steps"),
    ("N not an integer", "fix sp all dsph/spectrum 1.5 out.dat v_s\n", "Fix dsph/spectrum: argument N: '1.5' is not an integer"),
    ("file missing", "fix sp all dsph/spectrum 10 v_s v_s\n", "Fix dsph/spectrum: argument 5 must be the output file name"),
    ("no values", "fix sp all dsph/spectrum 10 out.dat window hann\n", "Fix dsph/spectrum: no values to sample"),
    ("unknown keyword", "fix sp all dsph/spectrum 10 out.dat v_s foo 1\n", "Fix dsph/spectrum: unknown keyword 'foo' (allowed: window, detrend, npeaks, append)"),
    ("bad window", "fix sp all dsph/spectrum 10 out.dat v_s window kaiser\n", "Fix dsph/spectrum: window must be hann, hamming or rect, got 'kaiser'"),
    ("bad detrend", "fix sp all dsph/spectrum 10 out.dat v_s detrend cubic\n", "Fix dsph/spectrum: detrend must be none, mean or linear, got 'cubic'"),
    ("bad npeaks", "fix sp all dsph/spectrum 10 out.dat v_s npeaks 0\n", "Fix dsph/spectrum: npeaks must be between 1 and 1000, got 0"),
    ("bad append", "fix sp all dsph/spectrum 10 out.dat v_s append maybe\n", "Fix dsph/spectrum: append must be yes or no, got 'maybe'"),
    ("keyword without value", "fix sp all dsph/spectrum 10 out.dat v_s npeaks\n", "Fix dsph/spectrum: keyword npeaks needs a value"),
    ("value after keywords", "fix sp all dsph/spectrum 10 out.dat v_s npeaks 2 v_s\n", "Fix dsph/spectrum: value 'v_s' after the keywords"),
    ("unknown variable", "fix sp all dsph/spectrum 10 out.dat v_nope\n", "Fix dsph/spectrum: variable 'nope' of value v_nope does not exist"),
    ("atom-style variable", "fix sp all dsph/spectrum 10 out.dat v_a\n", "Fix dsph/spectrum: variable a of value v_a is not an equal-style variable"),
    ("unknown compute", "fix sp all dsph/spectrum 10 out.dat c_nope\n", "Fix dsph/spectrum: compute ID 'nope' of value c_nope does not exist"),
    ("compute without vector", "fix sp all dsph/spectrum 10 out.dat c_thermo_pe[1]\n", "Fix dsph/spectrum: compute thermo_pe of value c_thermo_pe[1] does not calculate a global vector"),
    ("compute vector out of range", "fix sp all dsph/spectrum 10 out.dat c_thermo_temp[7]\n", "Fix dsph/spectrum: value c_thermo_temp[7] is out of range: compute thermo_temp has 6 vector elements"),
    ("compute without scalar", "compute cp all property/atom x\nfix sp all dsph/spectrum 10 out.dat c_cp\n", "Fix dsph/spectrum: compute cp of value c_cp does not calculate a global scalar"),
    ("array element", "fix sp all dsph/spectrum 10 out.dat c_thermo_temp[1][1]\n", "Fix dsph/spectrum: invalid value 'c_thermo_temp[1][1]'"),
    ("unknown fix", "fix sp all dsph/spectrum 10 out.dat f_nope\n", "Fix dsph/spectrum: fix ID 'nope' of value f_nope does not exist"),
    ("fix without scalar", "fix sp all dsph/spectrum 10 out.dat f_nve\n", "Fix dsph/spectrum: fix nve of value f_nve does not calculate a global scalar"),
    ("fix at an incompatible interval", "fix av all ave/time 5 1 5 v_s\nfix sp all dsph/spectrum 2 out.dat f_av\n", "Fix dsph/spectrum: fix av of value f_av is computed every 5 steps, which does not divide the sampling interval 2"),
]
for what, tail, text in cases:
    out = run(HEAD + V + tail, expect_fail=True)
    check(text in out, "{}: error says '{}'".format(what, text), out)

# output file that cannot be written: error at the end of the run
out = run(HEAD + V + "fix sp all dsph/spectrum 1 /nonexistent/dir/psd.dat v_s\nrun 20\n", expect_fail=True)
check("Fix dsph/spectrum sp: cannot open output file /nonexistent/dir/psd.dat" in out,
      "unwritable file: error names the fix and the file", out)

# --- SPH end to end: examples/spectrum/in.spectrum ------------------------
# The modal amplitude of a standing P-wave (20 particles per wavelength)
# peaks at the analytic frequency c_L / lambda (c_L of steel_like, read from
# the materials file here) less the SPH dispersion at this resolution, and
# its kinetic energy at twice that. Measured: both 2.35 % below (the zero
# crossings of examples/wave at ppw 20 give 2.3 %); checked: below, and
# within 3.5 % (1.5 times the measured offset; the bin is 5 % of f0).
steel = material("steel_like")
ex = os.path.join(SOURCE_DIR, "examples")
with open(os.path.join(ex, "spectrum", "in.spectrum")) as f:
    text = f.read().replace("../../potentials/", os.path.join(SOURCE_DIR, "potentials") + "/")
tmp4 = tempfile.mkdtemp(prefix="dsph_spectrum_")
out = run(text, cwd=tmp4)
s = verify_lines(out)["wave_spectrum"]
check(all(s[c] == steel[c] for c in ("rho0", "K", "G")),
      "in.spectrum: rho0, K, G of the input are steel_like's in the materials file")
f0 = steel["cL"] / s["lambda"]
for key, f, what in (("mode", f0, "modal amplitude"), ("ke", 2.0 * f0, "kinetic energy c_E[1]")):
    off = (s[key] - f) / f
    check(-0.035 < off < 0.0, "SPH wave: {} peaks at {:.6g} Hz, {:.2%} from {} = {:.6g} Hz "
          "(within -3.5 %)".format(what, s[key], off, "c_L/lambda" if key == "mode" else "2 c_L/lambda", f))
check(abs(s["ke"] - 2 * s["mode"]) < 0.25 * s["df"],
      "kinetic energy peaks at twice the mode frequency ({:.6g} Hz) within a quarter bin".format(s["ke"]))
check(os.path.exists(os.path.join(tmp4, "spectrum.dat")), "example writes spectrum.dat")
