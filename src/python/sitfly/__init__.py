"""sitfly in Python: the stages of the C++ pipeline (reduction, identification, body,
simulation, validation, jump logs, export) with numpy arrays out.

    import sitfly
    red = sitfly.reduce("tunnel_data/sitfly-2010")
    models = sitfly.identify(red).models

Units are in the names (SI inside, degrees at the edges: alpha_deg); a fatal input error
raises sitfly.Error with the one-line message of the CLI; diagnostics are returned.
"""

from ._core import *  # noqa: F401,F403
from ._core import __version__, Reduction  # noqa: F401


def _dataframe(columns):
    import pandas

    return pandas.DataFrame(columns)


def _coefficients(self):
    """The reduced points: a pandas DataFrame when pandas is importable, else the dict of
    numpy arrays of Reduction.arrays() (the columns of coefficients.csv)."""
    columns = self.arrays()
    try:
        return _dataframe(columns)
    except ImportError:
        return columns


Reduction.coefficients = property(_coefficients)
