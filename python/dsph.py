"""DAMAGE-SPH styles in a LAMMPS instance of Debian's python3-lammps
(the same 29Sep2021 library as build/lmp).

    from lammps import lammps
    import dsph                      # installed, or python/ of the source tree on sys.path
    lmp = lammps()
    dsph.register(lmp)               # pair_style dsph/solid, fix dsph/*, compute dsph/*
    lmp.file("koyna.in")
    damage = dsph.damage(lmp)        # numpy arrays over the local atoms:
    S = dsph.stress(lmp)             # deviatoric stress xx yy zz xy xz yz (state)
    s = dsph.stress_measures(lmp)    # the 10 columns of compute dsph/stress/atom

register() loads libdsph_python.so (a C entry point plus the package's
styles, linked against liblammps0) with ctypes and inserts the styles into
the instance's style maps, as build/lmp does. Found as $DSPH_PYTHON_LIB, else
next to this file (cmake --install puts both in PREFIX/lib/python3/dist-packages)
or in ../build/ (the source tree).
As with build/lmp, the LAMMPS command 'clear' drops the styles: call
register() again after it.
"""

import ctypes
import os

_here = os.path.dirname(os.path.abspath(__file__))
_lib = None


def library_path():
    env = os.environ.get("DSPH_PYTHON_LIB")
    if env:
        return env
    for d in (_here, os.path.join(_here, "..", "build")):
        p = os.path.normpath(os.path.join(d, "libdsph_python.so"))
        if os.path.exists(p):
            return p
    raise FileNotFoundError("libdsph_python.so not found next to {} or in ../build/; "
                            "build the package or set DSPH_PYTHON_LIB".format(_here))


def register(lmp):
    """Register the DAMAGE-SPH styles in the lammps() instance `lmp`;
    returns the number of styles."""
    global _lib
    if _lib is None:
        # RTLD_GLOBAL: the styles resolve LAMMPS' symbols in the liblammps.so.0
        # that python3-lammps already loaded
        _lib = ctypes.CDLL(library_path(), mode=ctypes.RTLD_GLOBAL)
        _lib.dsph_register_styles.argtypes = [ctypes.c_void_p]
        _lib.dsph_register_styles.restype = ctypes.c_int
    return _lib.dsph_register_styles(lmp.lmp)


def _custom(lmp, name, dim=1):
    """A copy of a per-atom custom array of fix dsph/integrate, local atoms."""
    import numpy as np
    from lammps import LAMMPS_DOUBLE, LAMMPS_DOUBLE_2D
    nlocal = lmp.extract_global("nlocal")
    ptr = lmp.extract_atom(name, LAMMPS_DOUBLE if dim == 1 else LAMMPS_DOUBLE_2D)
    if not ptr:
        raise KeyError("no per-atom array {} (is fix dsph/integrate defined?)".format(name))
    if nlocal == 0:
        return np.zeros((0,) if dim == 1 else (0, dim))
    if dim == 1:
        return np.ctypeslib.as_array(ptr, shape=(nlocal,)).copy()
    # LAMMPS' 2d arrays are one contiguous block behind the row pointers
    return np.ctypeslib.as_array(ptr[0], shape=(nlocal * dim,)).reshape(nlocal, dim).copy()


def damage(lmp):
    """Damage D of the local atoms (numpy array, atom order of lmp)."""
    return _custom(lmp, "d_dsph_damage")


def stress(lmp):
    """Deviatoric stress S (xx yy zz xy xz yz) of the local atoms, (nlocal, 6)."""
    return _custom(lmp, "d2_dsph_stress", dim=6)


COLUMNS = ("pressure", "von_mises", "sigma_max", "sxx", "syy", "szz", "sxy", "sxz", "syz",
           "damage")


def stress_measures(lmp, group="all", compute_id="dsph_py_stress"):
    """The per-atom array of compute dsph/stress/atom (columns COLUMNS: the
    acting stress, tensile principal stresses scaled by 1 - D) of the local
    atoms at the current step, (nlocal, 10). Defines the compute (once) if
    the input did not."""
    import numpy as np
    from lammps import LMP_STYLE_ATOM, LMP_TYPE_ARRAY
    defined = getattr(lmp, "_dsph_computes", set())
    if compute_id not in defined:
        lmp.command("compute {} {} dsph/stress/atom".format(compute_id, group))
        defined.add(compute_id)
        lmp._dsph_computes = defined
    nlocal = lmp.extract_global("nlocal")
    a = lmp.numpy.extract_compute(compute_id, LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
    return np.array(a[:nlocal])
