"""bouncekit's reduced models from Python (docs/python.md).

A sphere settling onto a wall in a viscous fluid: its coefficient of
restitution from the reduced model (the paper's eqs 5.1-5.6), the
elastohydrodynamic film theory (Davis, Serayssol & Hinch 1986), and the
inverse problems, computed by the same C++ code as the ``bouncekit`` CLI:

    reduced(...)          the record of ``bouncekit reduced --json`` (a dict)
    sweep(...)            ``bouncekit sweep``'s columns as NumPy arrays
    brenner_lambda(h)     lambda(h/a), eq 5.6, elementwise over arrays
    added_mass(h, kind)   C_M(h/a), eq 5.4 and the other forms, elementwise
    ehd(...)              the record of ``bouncekit ehd --json``
    infer_roughness(...)  the record of ``bouncekit infer-roughness --json``
    uncertainty(...)      the band of ``bouncekit reduced --uncertainty``
    read_run(DIR)         a CFD run's time series and summary.json

Lengths are in units of the sphere radius a, velocities of the terminal
velocity V_t. Bad arguments raise ValueError with the CLI's exit-2 message;
a numerical failure raises ArithmeticError.
"""

from . import _bouncekit
from ._bouncekit import __version__, brenner, brenner_lambda, sweep_columns
from ._read_run import Run, read_run

__all__ = ["reduced", "sweep", "brenner", "brenner_lambda", "added_mass", "ehd", "infer_roughness",
           "uncertainty", "read_run", "Run", "sweep_columns", "__version__"]


def _model(rho_ratio, e_dc, h0, rtol, added_mass, added_mass_gradient, history):
    return _bouncekit._Model(float(rho_ratio), float(e_dc), float(h0), float(rtol), str(added_mass),
                             bool(added_mass_gradient), bool(history))


def reduced(St=None, rho_ratio=None, h_min=None, e_dc=None, *, h0=20.0, added_mass="fit", bounces=1,
            rtol=1e-10, added_mass_gradient=False, history=False, history_tmin=None, history_tmax=None,
            case=None):
    """One run of the reduced model: the dict ``bouncekit reduced --json`` prints.

    St is the terminal-velocity Stokes number rho_p V_t d/(9 mu), rho_ratio
    rho_p/rho_f, h_min the roughness height (the contact gap) / a, e_dc the dry
    coefficient of restitution. ``case=FILE`` runs a dimensional case file
    instead (``reduced --case FILE --json``). The first bounce's fields are at
    the top level (eps, eps_over_edc, St, St_star, ...), every bounce in
    ``"bounces"``.
    """
    if case is not None:
        given = [n for n, v in (("St", St), ("rho_ratio", rho_ratio), ("h_min", h_min), ("e_dc", e_dc)) if v is not None]
        if given:
            raise ValueError("--case excludes " + ", ".join("--" + n.replace("_", "-") for n in given))
        return _bouncekit._reduced_case(str(case), float(rtol))
    missing = "".join(f" --{flag}" for flag, v in (("St", St), ("rho-ratio", rho_ratio), ("hmin", h_min),
                                                   ("edc", e_dc)) if v is None)
    if missing:
        raise ValueError("reduced: missing" + missing + " (nondimensional mode needs --St, --rho-ratio, --hmin, "
                         "--edc; or give --case FILE)")
    return _bouncekit._reduced(float(St), float(rho_ratio), float(h_min), float(e_dc), float(h0), str(added_mass),
                               int(bounces), float(rtol), bool(added_mass_gradient), bool(history),
                               history_tmin, history_tmax)


def sweep(St="10:1000:20log", h_min="1e-5:1e-2:7log", *, rho_ratio, e_dc, h0=20.0, added_mass="fit", rtol=1e-10,
          added_mass_gradient=False, history=False, jobs=None, shard=None, max_runs=1_000_000):
    """The reduced model over an St x h_min grid, St-major, as ``bouncekit sweep``.

    St and h_min are spec strings as the CLI's (``"10:1000:20log"``,
    ``"0.1:0.9:5lin"``, ``"1,2,5"``) or sequences of numbers. Returns a dict
    of NumPy arrays, one per column of the CLI's CSV (``sweep_columns``).
    Runs on ``jobs`` C++ threads (default: every core) with the GIL released;
    ``shard="K/N"`` runs the K-th of N parts, as ``sweep --shard``; more than
    ``max_runs`` runs (``--max-runs``) are refused before any is allocated.
    """
    model = _model(rho_ratio, e_dc, h0, rtol, added_mass, added_mass_gradient, history)
    return _bouncekit._sweep(St, h_min, model, int(jobs or _bouncekit._default_jobs), str(shard or ""), int(max_runs))


def added_mass(h, kind="fit"):
    """The added-mass coefficient C_M(h/a) of a sphere moving normal to a wall, elementwise.

    kind: "fit" (eq 5.4), "milne-thomson", "constant" (1/2) or "exact" (the image series).
    """
    return _bouncekit._added_mass(h, str(kind))


def ehd(St, epsilon, *, n=None, rho_max=None, rtol=None):
    """One elastohydrodynamic collision: the dict ``bouncekit ehd --St --epsilon --json`` prints."""
    d = _bouncekit._ehd_defaults
    pick = lambda v, key: d[key] if v is None else v  # noqa: E731
    return _bouncekit._ehd(float(St), float(epsilon), int(pick(n, "n")), float(pick(rho_max, "rho_max")),
                           float(pick(rtol, "rtol")))


def infer_roughness(eps, *, St=None, St_impact=None, rho_ratio=7.8 / 0.935, e_dc=0.97, h0=20.0, added_mass="fit"):
    """The roughness height h_min/a that reproduces a measured eps: ``bouncekit infer-roughness --json``."""
    if added_mass not in ("fit", "milne-thomson", "constant"):
        raise ValueError(f"--added-mass: {added_mass} not in {{fit,milne-thomson,constant}}")
    model = _model(rho_ratio, e_dc, h0, 1e-10, added_mass, False, False)
    return _bouncekit._infer_roughness(float(eps), None if St is None else float(St),
                                       None if St_impact is None else float(St_impact), model)


def uncertainty(spec, *, St, rho_ratio, h_min, e_dc, h0=20.0, added_mass="fit", rtol=1e-10, samples=1000, seed=1,
                jobs=1):
    """A Monte-Carlo band on eps: the ``"uncertainty"`` record of ``bouncekit reduced --uncertainty SPEC --json``.

    spec as the CLI's, e.g. ``"edc=0.97+-0.02,hmin=1e-4*[0.5,2]"``. The dict
    adds ``eps_samples``, every sample's eps in sampling order (NumPy).
    Reproducible for a seed, whatever ``jobs``.
    """
    model = _model(rho_ratio, e_dc, h0, rtol, added_mass, False, False)
    return _bouncekit._uncertainty(str(spec), float(St), float(h_min), model, int(samples), int(seed), int(jobs))

