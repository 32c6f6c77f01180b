"""tiltlab from Python: steer swarms of particles that share one global command.

The package is a thin layer over tiltlab's C++ library (the same code as the ``tiltlab``
program). Worlds come from files of every format the program reads, from text, or from
NumPy arrays; every question (``analyze``, ``collect``, ``smt``, ``reduce``/``verify``,
``generate``, ``check_bounds``, ``check_worst``) returns a :class:`Result` whose
attributes and ``to_dict()`` are the fields of the program's ``--json`` object. Every plan
returned has been replayed by the independent validator. Searches run without the GIL;
Ctrl-C stops them and raises ``KeyboardInterrupt``. Bad input raises :class:`InputError`
(a ``ValueError`` with ``file``, ``line``, ``column`` and ``message``); internal errors
raise ``RuntimeError``. See docs/python.md.
"""
import copy as _copy
import os as _os

from . import _tiltlab
from ._tiltlab import InputError, Model, World

__all__ = [
    "World", "Model", "InputError", "Result", "SimulationResult", "RepairResult",
    "load", "from_text", "simulate", "render",
    "analyze", "collect", "repair", "smt", "reduce", "verify", "generate", "check_bounds", "check_worst",
    "family_names", "checker_names",
]
__version__ = "0.1.0"


for _cls in (InputError, Model, World):
    _cls.__module__ = "tiltlab"


def _input_error(what, message):
    err = InputError(f"{what}: {message}")
    err.file, err.line, err.column, err.message = what, 0, 0, message
    return err


def _model(world, model, particles, sticky):
    """The Model of a call on `world` (model may already be a Model): each part given wins,
    else the world's ``; model`` line, else discrete small -- as in the program."""
    if isinstance(model, Model):
        if particles is not None or sticky is not None:
            raise _input_error("model", "give particles/sticky inside the Model, not beside it")
        return model
    return _tiltlab.choose_model(world, model, particles, sticky)


def _plan_text(plan):
    """A plan as move letters: a string, or a result with a plan (`simulate`'s are its `moves`)."""
    if isinstance(plan, str):
        return plan
    text = plan._plan() if isinstance(plan, Result) else None
    if isinstance(text, str):
        return text
    raise _input_error("plan", "expected a string of move letters (u d l r f b) or a result with a plan")


class Result:
    """The answer to a question: the fields of the program's ``--json`` object.

    Fields are attributes (``r.length``, ``r.optimal``, ``r.plan``, ...) and items
    (``r["length"]``); ``to_dict()`` returns a copy of the whole object, exactly the JSON
    the program prints (for one world, with ``world`` the name it was read from).
    A result that holds a plan draws it in Jupyter.
    """

    def __init__(self, command, fields, world=None, model=None):
        self._command = command
        self._fields = fields
        self._world = world
        self._model = model

    @property
    def command(self):
        """The program command whose --json this is (e.g. "collect")."""
        return self._command

    def to_dict(self):
        """The fields as a dict (a deep copy), the program's --json object."""
        return _copy.deepcopy(self._fields)

    def __getattr__(self, name):
        fields = self.__dict__.get("_fields", {})
        if name in fields:
            return fields[name]
        raise AttributeError(f"{self._command} result has no field '{name}'")

    def __getitem__(self, name):
        return self._fields[name]

    def __contains__(self, name):
        return name in self._fields

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._fields))

    def __repr__(self):
        keys = [k for k in ("algorithm", "status", "verdict", "result", "length", "optimal", "plan", "verified")
                if k in self._fields]
        inner = ", ".join(f"{k}={self._fields[k]!r}" for k in keys)
        return f"<tiltlab {self._command} result {inner}>"

    def _plan(self):
        plan = self._fields.get("plan", self._fields.get("moves") if self._command == "simulate" else None)
        return plan if isinstance(plan, str) else None

    def _repr_png_(self):
        if self._world is None or self._plan() is None:
            return None
        return render(self._world, self._plan(), model=self._model)


class SimulationResult(Result):
    """``simulate``'s answer: the fields of ``tiltlab simulate --json`` plus

    * ``trace``: per-step unique-position counts (a list of ``length + 1`` ints) for
      ``trace="unique"``, or per-step occupancy for ``trace="occupancy"`` (an int32 array
      of shape ``(length + 1,) + world.shape``: how many of the initial particles are in
      each cell after each prefix), or None;
    * ``final_array``: the occupied cells after the plan, a bool array of ``world.shape``.
    """

    def __init__(self, fields, trace, final_array, world, model):
        super().__init__("simulate", fields, world, model)
        self.trace = trace
        self.final_array = final_array


def load(path, *, threshold=0.5, largest_component=False, swamp_water="free", crop=None, resize=None,
         resample="nearest", format=None, cell_size=None):
    """Reads a world file: .tilt, Moving AI .map, PBM/PGM/PNG images, WKT polygons (.wkt).

    The format comes from ``format`` ("tilt", "map", "pbm", "pgm", "png"), else the
    content, else the extension. Image options as on the command line: ``threshold``
    (a pixel is free when brightness/max is above it), ``crop=(x, y, width, height)``,
    ``resize=(width, height)``, ``resample="nearest"|"average"``; ``largest_component``
    keeps only the largest connected free component; ``swamp_water="blocked"`` makes .map
    S and W cells obstacles; WKT files need ``cell_size``.
    """
    return _tiltlab.load(_os.fspath(path), threshold, largest_component, swamp_water,
                         None if crop is None else list(crop), None if resize is None else list(resize),
                         resample, format, cell_size)


def from_text(text, *, name="<text>", threshold=0.5, largest_component=False, swamp_water="free", crop=None,
              resize=None, resample="nearest", format=None):
    """Parses a world from text (``str``, e.g. .tilt rows) or bytes (e.g. an image file's
    content); ``name`` appears in error messages and as the result's ``world`` field.
    Options as for :func:`load`."""
    data = text.encode() if isinstance(text, str) else bytes(text)
    return _tiltlab.from_text(data, name, threshold, largest_component, swamp_water,
                              None if crop is None else list(crop), None if resize is None else list(resize),
                              resample, format)


def simulate(world, plan, *, model=None, particles=None, sticky=None, trace="unique", check=True, slip=None,
             trials=1000, seed=1):
    """Applies the plan (move letters) under a motion model; returns a :class:`SimulationResult`.

    ``model`` is "discrete"/"maximal" or a :class:`Model`; ``particles`` "small"/"large";
    ``sticky`` (default: on for large particles) lets target cells absorb particles. What
    is not given comes from the world's ``; model`` line, as in every call and the program.
    ``trace`` is "unique", "occupancy" or None; ``check`` replays the plan with the
    independent reference simulator too and raises RuntimeError if the two disagree.
    ``slip=P`` (0..1) adds the field ``slip``: the plan's collection probability when each
    particle fails to move with probability P at every command, over ``trials`` seeded
    trials (``tiltlab simulate --slip P --trials N --seed S``).
    """
    m = _model(world, model, particles, sticky)
    fields, trace_data, final = _tiltlab.simulate(world, _plan_text(plan), m, trace, check, slip, trials, seed)
    return SimulationResult(fields, trace_data, final, world, m)


def render(world, plan=None, *, frames="auto", format="png", model=None, particles=None, sticky=None,
           cell_size=0, columns=0, title="", counts=True, grid=True, highlights=None):
    """Draws the world, or the plan as a grid of frames; returns PNG, SVG or PDF bytes.

    ``frames``: "every:K", "all", "ends" or "auto" (about eight frames); ``highlights``:
    a dict label -> cells (a bool array of the world's shape or a list of (x, y)).
    """
    m = _model(world, model, particles, sticky)
    marks = list((highlights or {}).items())
    return _tiltlab.render(world, None if plan is None else _plan_text(plan), frames, format, m, cell_size,
                           columns, title, counts, grid, marks)


def collect(world, algorithm="auto", *, strategy=None, seed=1, width=0, cell=None, max_horizon=0, threads=0,
            model=None, particles=None, sticky=None, max_nodes=0, max_memory_mb=0, max_seconds=0, allow_loss=None,
            ignore_sensitive=False, evaluate_slip=None, trials=1000, progress=None):
    """A plan that collects the swarm: the fields of ``tiltlab collect --json`` (``status``,
    ``plan``, ``length``, ``optimal``, ``lower_bound``, ``nodes_expanded``, ``verified``,
    ``note``, ...), computed by the library's one collect call (the program's own).

    ``algorithm``: "auto" (exact when the world is small enough, greedy otherwise),
    "bfs" (the paper's Alg. 1), "exact", "collect_ab" (Alg. 2; ``strategy`` one of
    "closest", "furthest", "connect_to_first", "random", "first_to_last", with ``seed``),
    "greedy" (``strategy`` "backward", "eppstein" or "rate"), "beam" (``width``) or
    "sticky" (Theorem 4, large particles). ``cell=(x, y)``: collect on that cell.
    Worlds with exits: ``allow_loss`` (an int, or "all") particles may be lost; with
    sensitive cells ``ignore_sensitive=True`` lets particles rest on them (``--allow-loss``,
    ``--ignore-sensitive``). ``evaluate_slip=P`` adds ``slip``, the verified plan's
    estimate under slip over ``trials`` trials seeded by ``seed`` (``--evaluate-slip``).
    ``progress(seconds)`` is called about every 50 ms; return False to stop the search.
    """
    m = _model(world, model, particles, sticky)
    fields = _tiltlab.collect(world, algorithm, strategy, seed, width, cell, max_horizon, threads, m, max_nodes,
                              max_memory_mb, max_seconds, allow_loss, ignore_sensitive, evaluate_slip, trials, progress)
    return Result("collect", fields, world, m)


def analyze(world, *, model=None, particles=None, sticky=None, max_nodes=0, max_memory_mb=None, max_seconds=0,
            allow_loss=None, ignore_sensitive=False, progress=None):
    """Can the world's particles be collected? The fields of ``tiltlab analyze --json``:
    ``verdict`` ("collectable", "not_collectable", "unknown"), ``reason``, ``explanation``,
    ``witness``, ``plan`` (validated), ``facts``. ``max_memory_mb=None`` means 2048, the
    program's default. ``allow_loss`` and ``ignore_sensitive`` as for :func:`collect`.
    ``progress(seconds)`` is called about every 50 ms; return False to stop.
    """
    m = _model(world, model, particles, sticky)
    memory = 2048 if max_memory_mb is None else max_memory_mb
    return Result("analyze", _tiltlab.analyze(world, m, max_nodes, memory, max_seconds, allow_loss, ignore_sensitive,
                                              progress), world, m)


class RepairResult(Result):
    """``repair``'s answer: the fields of ``tiltlab repair --json`` (``answer``, ``walls``,
    ``minimal``, ``plan``, ...; ``output`` is None) and ``repaired``, the world with the
    walls (None when no set was found)."""

    def __init__(self, fields, repaired, world, model):
        super().__init__("repair", fields, world, model)
        self.repaired = repaired


def repair(world, *, max_walls=3, seed=1, model=None, particles=None, sticky=None, allow_loss=None,
           ignore_sensitive=False, max_nodes=0, max_memory_mb=0, max_seconds=0, progress=None):
    """Virtual walls (``tiltlab repair``): the fewest extra obstacle cells (at most
    ``max_walls``) that make the goal achievable, with a verified plan for the repaired
    world. ``allow_loss`` and ``ignore_sensitive`` as for :func:`collect`; ``seed`` picks
    the random sets tried where a size has too many to try all.
    """
    m = _model(world, model, particles, sticky)
    fields, repaired = _tiltlab.repair(world, max_walls, seed, m, max_nodes, max_memory_mb, max_seconds, allow_loss,
                                       ignore_sensitive, progress)
    return RepairResult(fields, repaired, world, m)


def smt(world, *, goal="collect", model=None, particles=None, sticky=None, particle=None, cell=None, target=None,
        max_horizon=30, max_seconds=0, max_memory_mb=0, prune=True, smt2=False, allow_loss=None, ignore_sensitive=False,
        progress=None):
    """Bounded-horizon reachability by Z3: the fields of ``tiltlab smt --json``.

    ``goal``: "collect", "deliver" (``particle=(x, y)`` or the world's designated one, to a
    target cell), "occupy" (``cell=(x, y)``) or "reach" (``target`` = a World whose
    particles are the goal). ``result`` is "found" (a shortest plan, validated),
    "none_within_horizon" (a proof up to ``max_horizon``) or "unknown". ``smt2=True`` adds
    the last query as SMT-LIB 2 text in the field ``smt2``. ``allow_loss`` and
    ``ignore_sensitive`` as for :func:`collect`.
    """
    m = _model(world, model, particles, sticky)
    fields = _tiltlab.smt(world, goal, m, particle, cell, target, max_horizon, max_seconds, max_memory_mb, prune, smt2,
                          allow_loss, ignore_sensitive, progress)
    return Result("smt", fields, world, m)


class ReductionResult(Result):
    """``reduce``'s answer: the fields of ``tiltlab reduce --json`` and ``world``, the
    gadget world (large particles, maximal moves; ``world.designated`` is the particle to
    deliver to the target cell)."""

    def __init__(self, fields, world):
        super().__init__("reduce", fields, world, Model("maximal", "large", False))
        self.world = world


def reduce(formula, *, variables=None, assignment=None):
    """3SAT -> full tilt: the gadget world of a formula (a DIMACS path, or clauses as lists
    of nonzero ints). With ``assignment`` ("1 -2 3" or [1, -2, 3]) builds its delivering
    plan (validated) when it satisfies the formula."""
    fields, world = _tiltlab.reduce(_os.fspath(formula) if isinstance(formula, _os.PathLike) else formula,
                                    variables, assignment)
    return ReductionResult(fields, world)


def verify(formula, *, variables=None, max_nodes=0, max_memory_mb=2048, max_seconds=0, progress=None):
    """``tiltlab reduce --verify``: decides the formula with Z3 and its gadget world by
    exhaustive search and reports whether they agree (``verdict``: "satisfiable",
    "unsatisfiable" or "unknown"; a disagreement raises RuntimeError)."""
    f = _os.fspath(formula) if isinstance(formula, _os.PathLike) else formula
    return Result("reduce", _tiltlab.verify(f, variables, max_nodes, max_memory_mb, max_seconds, progress))


def generate(family, size=10, seed=1, *, loops=0.1, density=0.2, target=None):
    """A seeded world of a family (see :func:`family_names`): same arguments, same world.
    ``target``: "none", "centre", "random" or "corner" adds a (sticky) target cell."""
    return _tiltlab.generate(family, size, seed, loops, density, target)


def family_names():
    """The world families :func:`generate` knows."""
    return _tiltlab.family_names()


def checker_names():
    """The bound checkers :func:`check_bounds` knows."""
    return _tiltlab.checker_names()


def _size_range(sizes):
    if sizes is None:
        return None
    if isinstance(sizes, int):
        return (sizes, sizes)
    lo, hi = sizes
    return (int(lo), int(hi))


def check_bounds(*, families=None, checkers=None, sizes=None, seeds=3, quick=False, max_seconds=0, progress=None):
    """The paper's bounds checked on generated worlds: the fields of ``tiltlab check
    bounds --json`` (``holds``, and per checker its runs, ratios and fitted exponents).
    ``sizes`` is a size or a range (a, b) of the families' own parameter."""
    fields = _tiltlab.check_bounds(list(families or []), list(checkers or []), _size_range(sizes), seeds, quick,
                                   max_seconds, progress)
    return Result("check bounds", fields)


class WorstResult(Result):
    """``check_worst``'s answer: the fields of ``tiltlab check worst --json`` and
    ``worlds``, the worst world found for each box side."""

    def __init__(self, fields, worlds):
        super().__init__("check worst", fields)
        self.worlds = worlds


def check_worst(*, objective="collect_ab", strategy="connect_to_first", sizes=(3, 6), iterations=1000, seed=1,
                exponent=3, max_nodes=0, max_seconds=0, progress=None):
    """Local search for the square boxes whose worlds need the most commands (objective
    "collect_ab", "collect_ab_pair", "best_heuristic" or "exact")."""
    fields, worlds = _tiltlab.check_worst(objective, strategy, _size_range(sizes), iterations, seed, exponent,
                                          max_nodes, max_seconds, progress)
    return WorstResult(fields, worlds)


def _world_png(self):
    return render(self)


World._repr_png_ = _world_png
World.from_text = staticmethod(from_text)
World.load = staticmethod(load)
