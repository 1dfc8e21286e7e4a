"""Numbers in materials files, accelerogram files and the arguments of the
package's commands are parsed strictly (src/DAMAGE-SPH/dsph_parse.h): an
overflow (1e999), nan, inf, an underflow (1e-400) and an empty field stop
LAMMPS with one wording that names the file, the line and the field, or the
command and the argument; -0 is read as 0 and then meets the value's range
check. Before, 1e999 in a materials file ended LAMMPS with an uncaught
std::out_of_range, and utils::numeric turned 1e999 into inf and 1e-400
into 0 in commands."""

import os
import tempfile
from lmprun import run, check
from dsph_inputs import BLOCK_2D, SOLIDS, ground_input

tmp = tempfile.mkdtemp(prefix="dsph_numbers_")

OVERFLOW = "'1e999' is out of range (overflow: the magnitude exceeds the largest double, 1.8e308)"
UNDERFLOW = "'1e-400' is out of range (underflow: non-zero but below 2.2e-308; write 0 for zero)"
NAN = "'nan' is not a finite number (nan and inf are not allowed)"
INF = "'inf' is not a finite number (nan and inf are not allowed)"
BAD = [("1e999", OVERFLOW), ("nan", NAN), ("inf", INF), ("1e-400", UNDERFLOW)]

SOLID = BLOCK_2D.format(units="si")
PAIR = "pair_style dsph/solid 0.01\npair_coeff * * {} steel_like\n".format(SOLIDS)


def ground(fix_args):
    return ground_input(fix_args, 0.001)


LJ = """units lj
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
mass 1 1.0
fix nve all nve
variable s equal sin(time)
"""


def first_error(out):
    err = [l for l in out.splitlines() if l.startswith("ERROR")]
    return err[0] if err else ""


def expect(what, script, text, np=1):
    out = run(script + "run 0\n", expect_fail=True, cwd=tmp, np=np)
    err = first_error(out)
    check(text in err, "{}: error says '{}'".format(what, text), err or out)


def write(name, text):
    with open(os.path.join(tmp, name), "w") as f:
        f.write(text)
    return name


# --- materials file: line 3 is the material, the field is named -----------
HEAD = "# DATE: 2026-12-14 UNITS: si CONTRIBUTOR: test\n# name rho0 K G k m\n"
for tok, text in BAD:
    for col, name, line in ((2, "rho0", "a {} 1e9 1e9"), (3, "K", "a 1000 {} 1e9"),
                            (6, "m", "a 1000 1e9 1e9 1e18 {}")):
        f = write("m{}.dsph".format(col), HEAD + line.format(tok) + "\n")
        expect("materials file, {} as {}".format(tok, name),
               SOLID + "pair_style dsph/solid 0.01\npair_coeff * * {} a\n".format(f),
               "Pair coeff for dsph/solid: materials file {}, line 3: material a, column {} ({}): {}"
               .format(f, col, name, text))
f = write("mneg0.dsph", HEAD + "a 1000 -0 1e9\n")
expect("materials file, -0 as K", SOLID + "pair_style dsph/solid 0.01\npair_coeff * * {} a\n".format(f),
       "materials file mneg0.dsph, line 3: material a: bulk modulus K must be > 0")
f = write("mempty.dsph", HEAD + "a 1000  1e9\n")
expect("materials file, empty field", SOLID + "pair_style dsph/solid 0.01\npair_coeff * * {} a\n".format(f),
       "materials file mempty.dsph, line 3: material a has 2 values; expected 3")
f = write("mok.dsph", HEAD + "a 1000.0 1e9 1e9 1e18 9 -0.0e0\n")
expect("materials file, -0 as C_g", SOLID + "pair_style dsph/solid 0.01\npair_coeff * * {} a\n".format(f),
       "line 3: material a: crack speed C_g must be > 0")
# read on rank 0, the same error on every rank
f = write("m2.dsph", HEAD + "b 1000 1e9 1e9\na 1000 1e999 1e9\n")
expect("materials file on 2 ranks", SOLID + "pair_style dsph/solid 0.01\npair_coeff * * {} a\n".format(f),
       "materials file m2.dsph, line 4: material a, column 3 (K): " + OVERFLOW, np=2)

# --- pair_style dsph/solid arguments ---------------------------------------
CMD = "Pair style dsph/solid: argument "
for args, what in (("{} hfac 1.2", "dx"), ("0.01 hfac {}", "hfac"), ("0.01 visc {} 1", "visc alpha"),
                   ("0.01 visc 1 {}", "visc beta"), ("0.01 artstress {} 4", "artstress eps")):
    for tok, text in BAD + [('""', "the value is empty")]:
        expect("pair_style {}".format(args.format(tok)), SOLID + "pair_style dsph/solid " + args.format(tok) + "\n",
               CMD + what + ": " + text)
expect("pair_style dx -0", SOLID + "pair_style dsph/solid -0\n", "particle spacing dx must be > 0, got 0")
expect("pair_style hfac -0", SOLID + "pair_style dsph/solid 0.01 hfac -0\n", "hfac (h/dx) must be in [0.8, 3], got 0")
expect("pair_style dx 1-2", SOLID + "pair_style dsph/solid 1-2\n", CMD + "dx: '1-2' is not a number")
expect("artstress n overflow", SOLID + "pair_style dsph/solid 0.01 artstress 0.3 99999999999\n",
       CMD + "artstress n: '99999999999' is out of range (allowed: -2147483648 to 2147483647)")
expect("artstress n 4.5", SOLID + "pair_style dsph/solid 0.01 artstress 0.3 4.5\n",
       CMD + "artstress n: '4.5' is not an integer")
expect("flaws seed overflow", SOLID + "pair_style dsph/solid 0.01 flaws 1e999\n",
       CMD + "flaws seed: '1e999' is not an integer")
expect("flaws seed empty", SOLID + 'pair_style dsph/solid 0.01 flaws ""\n', CMD + "flaws seed: the value is empty")

# --- fix dsph/integrate arguments ------------------------------------------
CMD = "Fix dsph/integrate: argument "
for args, what in (("cfl {}", "cfl"), ("density_band {} 2", "density_band lo"),
                   ("density_band 0.5 {}", "density_band hi"), ("max_damage_step {}", "max_damage_step")):
    for tok, text in BAD + [('""', "the value is empty")]:
        expect("fix dsph/integrate {}".format(args.format(tok)),
               SOLID + PAIR + "fix int all dsph/integrate " + args.format(tok) + "\n", CMD + what + ": " + text)
expect("fix dsph/integrate cfl -0", SOLID + PAIR + "fix int all dsph/integrate cfl -0\n", "cfl must be in (0,1], got 0")

# --- fix dsph/ground arguments ---------------------------------------------
CMD = "Fix dsph/ground: argument "
for pos, what in ((0, "amplitude"), (1, "frequency"), (2, "phase")):
    for tok, text in BAD:
        vals = ["1.0", "10.0", "0.0"]
        vals[pos] = tok
        expect("sine x {}".format(" ".join(vals)), ground("sine x {}".format(" ".join(vals))),
               CMD + "sine x " + what + ": " + text)
expect("sine x frequency -0", ground("sine x 1 -0 0"), "frequency must be > 0 Hz, got -0")
expect("sine x with two numbers", ground("sine x 1 10 amplitude velocity"),
       "sine component x needs 3 numbers (amplitude, frequency [Hz], phase [rad]), got 2")
rec = write("ok.txt", "0 0\n1 1\n")
for tok, text in BAD + [('""', "the value is empty")]:
    expect("scale {}".format(tok), ground("file {} scale {}".format(rec, tok)),
           CMD + "scale: " + text)
expect("scale -0", ground("file {} scale -0".format(rec)),
       "scale must be a finite non-zero number, got -0")

# --- accelerogram files: the line and the value or column ------------------
AT2 = "PEER test\nline 2\nunits g\nNPTS=  4, DT= .0200 SEC\n"
for tok, text in BAD:
    f = write("v.at2", AT2 + "0.1 0.2\n0.3 {}\n".format(tok))
    expect("at2 sample {}".format(tok), ground("file {}".format(f)),
           "Fix dsph/ground: accelerogram file v.at2 (format at2), line 6: value 4 of the record: " + text)
    f = write("dt.at2", "PEER test\nline 2\nunits g\nNPTS=  2, DT= {} SEC\n0.1 0.2\n".format(tok))
    expect("at2 DT {}".format(tok), ground("file {}".format(f)),
           "accelerogram file dt.at2 (format at2), line 4: invalid PEER .AT2 header: DT: " + text)
    f = write("c.txt", "# t ax ay\n0.0 0.1 0.0\n0.1 0.2 {}\n".format(tok))
    expect("columns a_y {}".format(tok), ground("file {} map x y".format(f)),
           "accelerogram file c.txt (format columns), line 3: column 3 (a_y): " + text)
    f = write("t.txt", "0.0 0.1\n{} 0.2\n".format(tok))
    expect("columns t {}".format(tok), ground("file {}".format(f)),
           "accelerogram file t.txt (format columns), line 2: column 1 (t): " + text)
f = write("e.at2", AT2 + "0.1 0.2\n0.3\n")
expect("at2 empty field", ground("file {}".format(f)),
       "accelerogram file e.at2 (format at2), line 4: NPTS mismatch")
f = write("e.txt", "0.0 0.1 0.0\n0.1  0.2\n")
expect("columns empty field", ground("file {} map x y".format(f)),
       "accelerogram file e.txt (format columns), line 2: inconsistent number of columns")
f = write("z.at2", "PEER test\nline 2\nunits g\nNPTS=  2, DT= -0 SEC\n0.1 0.2\n")
expect("at2 DT -0", ground("file {}".format(f)), "DT must be > 0, found '-0'")
f = write("v2.at2", AT2 + "0.1 0.2\n0.3 1e999\n")
expect("at2 on 2 ranks", ground("file {}".format(f)),
       "accelerogram file v2.at2 (format at2), line 6: value 4 of the record: " + OVERFLOW, np=2)
# -0 in a record is a zero sample
f = write("neg0.txt", "-0 -0\n0.1 -0.0\n0.2 1.0\n")
out = run(ground("file {}".format(f)) + "run 0\n", cwd=tmp)
check("3 samples, t = 0 .. 0.2 s" in out, "a record with -0 samples is read (t from 0)", out)

# --- fix dsph/spectrum arguments -------------------------------------------
CMD = "Fix dsph/spectrum: argument "
for tok, text in (("1e999", "'1e999' is not an integer"), ("nan", "'nan' is not an integer"),
                  ("99999999999", "'99999999999' is out of range (allowed: -2147483648 to 2147483647)"),
                  ('""', "the value is empty"), ("1.5", "'1.5' is not an integer")):
    expect("spectrum N {}".format(tok), LJ + "fix sp all dsph/spectrum {} out.dat v_s\n".format(tok), CMD + "N: " + text)
    expect("spectrum npeaks {}".format(tok), LJ + "fix sp all dsph/spectrum 1 out.dat v_s npeaks {}\n".format(tok),
           CMD + "npeaks: " + text)
expect("spectrum N -0", LJ + "fix sp all dsph/spectrum -0 out.dat v_s\n", "sampling interval N must be > 0 steps")
