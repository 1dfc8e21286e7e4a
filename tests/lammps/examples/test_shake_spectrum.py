"""Spectrum of the kinetic energy of the shaken block (examples/shake, 1 s at
10 Hz through fix dsph/spectrum). With the steady ground motion (zero mean
velocity) KE ~ v^2 oscillates at 2f, so its top peak is at 20 Hz. Started
from rest, the ground and the block also drift at the mean velocity A/w,
and KE = m (V + u sin wt)^2 / 2 has a cross term 2 V u sin wt at f itself,
which then is the top peak, with 2f still among the peaks."""

import os
import re
from lmprun import run, check, example_copy

ex = example_copy("shake")    # in.shake runs in a temporary copy, its spectra land there
F = 10.0


def peaks(start):
    out = run(os.path.join(ex, "in.shake"), cwd=ex,
              variables={"start": start, "spectrum": "yes", "tend": 1.0,
                         "specfile": os.path.join(ex, "spectrum_{}.dat".format(start))})
    df = float(re.search(r"df = ([0-9.eE+-]+) Hz", out).group(1))
    found = [float(x) for x in re.findall(r"c_keb peak \d+: frequency ([0-9.eE+-]+) Hz", out)]
    check(len(found) >= 3, "start {}: {} peaks listed (df = {:.4g} Hz)".format(start, len(found), df))
    return found, df


steady, df = peaks("steady")
check(abs(steady[0] - 2 * F) <= df, "start steady: top peak {:.4g} Hz at 2f = {} Hz (within one bin)".format(
    steady[0], 2 * F))
rest, df = peaks("rest")
check(abs(rest[0] - F) <= df, "start rest: top peak {:.4g} Hz at f = {} Hz (drift x oscillation)".format(rest[0], F))
check(any(abs(p - 2 * F) <= df for p in rest), "start rest: 2f among the peaks {}".format(rest))
