"""Basin images: a 2-D slice of starting states (two states on a grid, the others at a base state),
each start's attractor from the census (runtime/attractors.py), and the basin entropy and boundary
basin entropy of Daza, Wagemakers, Georgeot, Guéry-Odelin and Sanjuán (Sci. Rep. 6, 31416, 2016).

The entropy: the image is cut into boxes of `box` x `box` starts (a remainder along an edge is left
out); in box i with shares p_ij of the labels j, S_i = -sum_j p_ij ln p_ij. The basin entropy S_b is
the mean of S_i over all boxes, the boundary basin entropy S_bb its mean over the boxes holding more
than one label. Every fate counts as a label of its own (escaped, undecided and failed starts too, as
Daza et al. count the escape as an attractor). S_bb > ln 2 is their sufficient condition for a
fractal boundary (the "ln 2 criterion"); it needs three labels or more in a box (two give at most
ln 2), so beside it the image gives the uncertainty exponent of Grebogi, McDonald, Ott and Yorke
(Phys. Lett. A 99, 415, 1983) by box counting: the share f(n) of boxes of n x n starts that hold
two labels or more scales as n^alpha, alpha = log2(f(2 box) / f(box)), and the boundary's box-
counting dimension is 2 - alpha: 1 (alpha = 1) for a smooth curve, above 1 for a fractal.
`fractal` is True where S_bb > ln 2 or alpha < ALPHA_FRACTAL (a dimension above 1.5, which no
smooth curve reaches at any resolution), else None: not shown, never "smooth"."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

import numpy as np

from .attractors import FATES, Census, census, centre
from .model import Model, ParameterError

# labels of the starts that end on no attractor (an attractor's label is its index)
NO_ATTRACTOR = {"undecided": -1, "escaped": -2, "failed": -3}
BOX = 5  # Daza et al.'s box of 5 x 5 starts
MIN_BOXES = 4  # the uncertainty exponent needs 4 x 4 boxes of twice the box at least
ALPHA_FRACTAL = 0.5  # an uncertainty exponent below this: a boundary of box-counting dimension above 1.5


@dataclass
class Basins:
    census: Census  # every start of the slice, row by row (y outer, x inner)
    axes: tuple  # the two states' names (x, y)
    values: tuple  # their grid values (x values, y values)
    base: list  # the state the others are held at
    labels: np.ndarray  # (len y, len x): the attractor's index, or NO_ATTRACTOR's label
    box: int
    entropy: float  # S_b
    boundary_entropy: float  # S_bb (NaN where no box holds two labels)
    boxes: int
    boundary_boxes: int
    uncertainty_exponent: float  # alpha from boxes of `box` and 2 `box` (NaN without a boundary)
    units: dict = field(default_factory=dict)  # the states' units, where the system declares them

    @property
    def fractal(self) -> bool | None:
        """True where S_bb > ln 2 or alpha < ALPHA_FRACTAL (module doc); None where not shown."""
        return True if self.boundary_entropy > math.log(2) or self.uncertainty_exponent < ALPHA_FRACTAL else None

    def to_xarray(self):
        """The census's Dataset with the image (`basin`, CF flags) on the two states' coordinates
        and the entropies as attributes."""
        ds = self.census.to_xarray()
        names = [f"attractor_{a}" for a in range(len(self.census.attractors))]
        labels = [*sorted(NO_ATTRACTOR.values()), *range(len(names))]
        meanings = [*(k for k, _ in sorted(NO_ATTRACTOR.items(), key=lambda kv: kv[1])), *names]
        x, y = self.axes
        ds = ds.assign_coords(
            {
                f"slice_{x}": (f"slice_{x}", self.values[0], {"long_name": x, "units": self.units.get(x, "1")}),
                f"slice_{y}": (f"slice_{y}", self.values[1], {"long_name": y, "units": self.units.get(y, "1")}),
            }
        )
        ds["basin"] = (
            (f"slice_{y}", f"slice_{x}"),
            self.labels,
            {"flag_values": labels, "flag_meanings": " ".join(meanings), "long_name": "the attractor a start ends on"},
        )
        ds.attrs.update(
            {
                "title": f"robochaos basins: {self.census.system}",
                "robochaos_result": "basins",
                "slice": json.dumps({"x": x, "y": y, "base": self.base}),
                "box": self.box,
                "basin_entropy": self.entropy,
                "boundary_basin_entropy": self.boundary_entropy,
                "boxes": self.boxes,
                "boundary_boxes": self.boundary_boxes,
                "uncertainty_exponent": self.uncertainty_exponent,
                "fractal": "yes" if self.fractal else "not shown",
            }
        )
        return ds

    def plot(self, path):
        """The image coloured by attractor, each attractor's section points on it, the entropies
        in the title (runtime/plots/basins.py, from `to_xarray()`), written to `path`."""
        from . import plots

        fig = plots.basins.draw(self.to_xarray())
        plots.save(fig, path)
        return fig


def basins(
    model: Model,
    params: dict | None,
    x: tuple,
    y: tuple,
    *,
    resolution: int | tuple = 200,
    base=None,
    box: int = BOX,
    threads: int | None = None,
    progress: bool = False,
    **settings,
) -> Basins:
    """The basin image over x = (state, low, high) and y = (state, low, high) at `resolution`
    starts along each (an int or (nx, ny)), the other states at `base` (a start's name or a state;
    default the census's centre), and its entropies (module doc)."""
    c = model.constants(params)
    nx, ny = (resolution, resolution) if isinstance(resolution, int) else tuple(resolution)
    (xn, xlo, xhi), (yn, ylo, yhi) = x, y
    for name, lo, hi, n in ((xn, xlo, xhi, nx), (yn, ylo, yhi, ny)):
        if name not in model.states:
            raise ParameterError(f"the slice names {name}, not a state of {model.name} ({', '.join(model.states)})")
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise ParameterError(f"the slice of {name} must be finite with low < high, got ({lo}, {hi})")
        if not (isinstance(n, int) and n >= box):
            raise ParameterError(f"the slice's resolution along {name} must be an integer >= the box ({box}), got {n}")
    if xn == yn:
        raise ParameterError(f"the slice needs two different states, got {xn} twice")
    if not (isinstance(box, int) and box >= 2):
        raise ParameterError(f"the entropy's box must be an integer >= 2 starts, got {box}")
    ref = centre(model, c) if base is None else model.start(base, c)
    xs, ys = np.linspace(float(xlo), float(xhi), nx), np.linspace(float(ylo), float(yhi), ny)
    i, j = model.states.index(xn), model.states.index(yn)
    starts = np.tile(ref, (nx * ny, 1))
    starts[:, i], starts[:, j] = np.tile(xs, ny), np.repeat(ys, nx)
    res = census(model, params, list(starts), threads=threads, progress=progress, **settings)
    labels = np.array(
        [e if f == FATES[0] else NO_ATTRACTOR[f] for f, e in zip(res.fates, res.ends_on)], dtype=int
    ).reshape(ny, nx)
    s_b, s_bb, n, nb = basin_entropy(labels, box)
    alpha = uncertainty_exponent(labels, box)
    return Basins(
        res, (xn, yn), (xs.tolist(), ys.tolist()), ref.tolist(), labels, box, s_b, s_bb, n, nb, alpha, dict(model.units)
    )


def boxes_of(labels, box: int) -> np.ndarray:
    """The image's boxes of box x box starts, one row each (a remainder at an edge left out)."""
    L = np.asarray(labels)
    rows, cols = L.shape[0] // box, L.shape[1] // box
    return L[: rows * box, : cols * box].reshape(rows, box, cols, box).swapaxes(1, 2).reshape(rows * cols, -1)


def uncertainty_exponent(labels, box: int = BOX) -> float:
    """alpha = log2(f(2 box) / f(box)), f(n) the share of n x n boxes holding two labels or more
    (module doc); NaN where no box of either size holds two, or the image holds fewer than
    MIN_BOXES x MIN_BOXES boxes of 2 box (too few to count)."""
    if min(np.shape(labels)) < MIN_BOXES * 2 * box:
        return math.nan
    shares = []
    for n in (box, 2 * box):
        cut = boxes_of(labels, n)
        shares.append(float(np.mean(cut.min(axis=1) != cut.max(axis=1))))
    return math.log2(shares[1] / shares[0]) if min(shares) > 0 else math.nan


def basin_entropy(labels, box: int = BOX) -> tuple[float, float, int, int]:
    """(S_b, S_bb, boxes, boundary boxes) of a label image (module doc)."""
    cut = boxes_of(labels, box)
    S = np.empty(len(cut))
    for b, cells in enumerate(cut):
        _, counts = np.unique(cells, return_counts=True)
        p = counts / cells.size
        S[b] = float(-np.sum(p * np.log(p)))
    boundary = S > 0
    return float(S.mean()), float(S[boundary].mean()) if boundary.any() else math.nan, len(S), int(boundary.sum())
