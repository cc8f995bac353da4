"""One module per figure; RENDER maps summary.json's figure names to their functions."""
from .centre_pressure import fig_centre_pressure
from .centre_spectrum import fig_centre_spectrum
from .contours import fig_contours
from .convergence import fig_convergence
from .ke import fig_ke
from .stability import fig_stability
from .work_precision import fig_work_precision

FIGURES = {  # name -> title; the order of the report follows summary.json's "figures"
    "centrePressure": "Centre pressure: acoustic noise of the initial state",
    "centreSpectrum": "Centre pressure: the noise's spectrum against the acoustic modes",
    "ke": "Kinetic energy decay",
    "convergence": "Convergence under mesh/particle refinement",
    "workPrecision": "Work-precision: velocity error against run time",
    "stability": "Stability map and error growth",
    "contours": "Pressure and vorticity fields against the analytic solution",
}


class Section:
    """What one figure contributes: the PNG (or why not), its table, its key findings."""

    def __init__(self, name):
        self.name = name
        self.title = FIGURES.get(name, name)
        self.file = None
        self.table = None
        self.note = None
        self.findings = []


RENDER = {"centrePressure": fig_centre_pressure, "centreSpectrum": fig_centre_spectrum,
          "ke": fig_ke, "convergence": fig_convergence,
          "workPrecision": fig_work_precision, "stability": fig_stability,
          "contours": fig_contours}
