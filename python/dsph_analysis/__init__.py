"""Analysis and plotting of DAMAGE-SPH runs: the figures and numbers of
doc/validation/. Every module is a command, run with python/ on the path:

  PYTHONPATH=../../python /usr/bin/python3 -m dsph_analysis.plot_koyna --movie   (from examples/koyna)
  PYTHONPATH=python /usr/bin/python3 -m dsph_analysis.stability_map plot        (from the source tree)

Each module's docstring says what it reads and writes."""

import os

# The source tree this package sits in (python/dsph_analysis): the modules
# that run examples or write doc/ figures find them from here.
SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
