"""Behaviour fusion (chapter §4.5.3, eqs. 4.2–4.4 and 4.10–4.12): strategies chosen by name.

Every strategy is a class in :data:`STRATEGIES` (``weighted-sum``,
``interval-weights``, ``goal-programming``, ``reliability``, ``combined``), built
by :func:`make_strategy` from a :class:`sarbot.config.FusionConfig`; a new strategy
is a new registered class, not a new ``if``. A strategy sees the objectives of the
*active* behaviours on a common candidate set (the preferred actions of the active
behaviours first, then every node of the (v, α) grid) and returns the index of
one candidate, the weights it used and a per-candidate score (higher = better,
the negated cost for minimising strategies). Inactive behaviours get weight 0;
the operator's weights are renormalised onto the simplex over the active ones.

Because each behaviour's own preferred action is a candidate and ties go to the
first candidate, a single active behaviour makes every strategy return exactly
that behaviour's own best action (the joystick alone drives the robot where the
stick points, off the grid nodes too) when the ideal point is 1 (the default).

:class:`BehaviourFusion` runs one tick: the behaviours, the reliability analysis
(:class:`ReliabilityEstimator`) and the strategy; its :class:`FusionResult`
carries the chosen (v, α), the weights, each behaviour's share, the strategy
and λ, so the console and the log can show why the robot moved; what crosses to
them is its :meth:`FusionResult.to_msg`, a :class:`sarbot.msgs.FusedCommand`.

λ is ``lam`` in Python (``lambda`` is a keyword) and ``lambda`` in the YAML
(``control.fusion.lambda``) and on the command line (``--lambda``, an override of
that key); at run time :meth:`BehaviourFusion.set_strategy` changes it.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np

from sarbot.config import BEHAVIOUR_NAMES, FusionConfig
from sarbot.control.behaviours import Behaviour, BehaviourOutput, behaviours_from_config
from sarbot.control.grid import ActionGrid
from sarbot.msgs import FusedCommand

_EPS = 1e-12


# --------------------------------------------------------------------------- helpers


def project_box_simplex(y: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Euclidean projection of each column of ``y`` (K, N) onto {low ≤ w ≤ high, Σw = 1}.

    w = clip(y − τ, low, high) with τ per column chosen so the column sums to 1;
    exact (Σw is piecewise linear in τ: it is evaluated at the 2K breakpoints and
    interpolated). ``low``, ``high`` have shape (K,); requires Σlow ≤ 1 ≤ Σhigh.
    """
    y = np.asarray(y, dtype=float)
    one_d = y.ndim == 1
    if one_d:
        y = y[:, None]
    lo = np.asarray(low, dtype=float)[:, None]
    hi = np.asarray(high, dtype=float)[:, None]
    if lo.sum() > 1 + 1e-9 or hi.sum() < 1 - 1e-9:
        raise ValueError(f"no weights on the simplex within [{low}, {high}]")
    bps = np.sort(np.concatenate([y - hi, y - lo], axis=0), axis=0)  # (2K, N), Σw decreasing in τ
    sums = np.stack([np.clip(y - t[None, :], lo, hi).sum(axis=0) for t in bps])  # (2K, N)
    # first breakpoint where the sum has dropped to <= 1
    k = np.argmax(sums <= 1.0 + 1e-15, axis=0)
    cols = np.arange(y.shape[1])
    k0 = np.maximum(k - 1, 0)
    s0, s1 = sums[k0, cols], sums[k, cols]
    t0, t1 = bps[k0, cols], bps[k, cols]
    frac = np.where(s0 - s1 > _EPS, (s0 - 1.0) / np.where(s0 - s1 > _EPS, s0 - s1, 1.0), 0.0)
    tau = np.where(k == 0, t1, t0 + np.clip(frac, 0, 1) * (t1 - t0))
    w = np.clip(y - tau[None, :], lo, hi)
    return w[:, 0] if one_d else w


def interval_vertices(low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Vertices (M, K) of the polytope {low ≤ w ≤ high, Σw = 1}: K−1 coordinates at a bound."""
    low, high = np.asarray(low, float), np.asarray(high, float)
    k = low.size
    verts: list[np.ndarray] = []
    for j in range(k):
        others = [i for i in range(k) if i != j]
        for bounds in itertools.product((0, 1), repeat=k - 1):
            w = np.empty(k)
            for i, b in zip(others, bounds):
                w[i] = high[i] if b else low[i]
            w[j] = 1.0 - w[others].sum()
            if low[j] - 1e-9 <= w[j] <= high[j] + 1e-9:
                w[j] = np.clip(w[j], low[j], high[j])
                if not any(np.allclose(w, v, atol=1e-9) for v in verts):
                    verts.append(w)
    if not verts:
        raise ValueError(f"no weights on the simplex within [{low}, {high}]")
    return np.array(verts)


def _deviation(O: np.ndarray, ideal: np.ndarray, p: float) -> np.ndarray:
    """|o_i(x) − o_i*|^p per behaviour and candidate, (K, N); p = inf gives |o − o*|."""
    dev = np.abs(O - ideal[:, None])
    return dev if np.isinf(p) or p == 1.0 else dev**p


def goal_programming_cost(O: np.ndarray, w: np.ndarray, ideal: np.ndarray, p: float) -> np.ndarray:
    """Eq. 4.4: Σ w_i |o_i(x) − o_i*|^p per candidate; p = inf: max_i w_i |o_i(x) − o_i*|."""
    dev = _deviation(O, ideal, p)
    if np.isinf(p):
        return (w[:, None] * dev).max(axis=0)
    return w @ dev


# --------------------------------------------------------------------------- context and registry


@dataclass(frozen=True)
class FusionContext:
    """What a strategy knows besides the objectives: all arrays over the active behaviours (K,)."""

    names: tuple[str, ...]
    weights: np.ndarray  # operator weights, on the simplex
    low: np.ndarray  # operator intervals (relaxed when inactive behaviours make them infeasible)
    high: np.ndarray
    ideal: np.ndarray  # o*
    activities: np.ndarray  # reliability activities r_i ∈ [0, 1] (eq. 4.11)
    admissible: np.ndarray | None = None  # (N,) bool: candidates the safety layer lets through


@dataclass(frozen=True)
class Choice:
    index: int
    weights: np.ndarray  # (K,)
    score: np.ndarray  # (N,), higher = better


STRATEGIES: dict[str, type["FusionStrategy"]] = {}


def register(cls: type["FusionStrategy"]) -> type["FusionStrategy"]:
    """Class decorator: make a strategy selectable by its ``name``."""
    STRATEGIES[cls.name] = cls
    return cls


def make_strategy(name: str, cfg: FusionConfig) -> "FusionStrategy":
    """The strategy called ``name`` with its parameters (p, λ) from ``cfg``."""
    if name not in STRATEGIES:
        raise ValueError(f"unknown fusion strategy {name!r}; expected one of {sorted(STRATEGIES)}")
    return STRATEGIES[name](cfg)


class FusionStrategy:
    """Base class: ``choose(O, ctx)`` with O the (K, N) objectives of the active behaviours."""

    name = "base"
    uses_lambda = False  # whether ``FusionConfig.lam`` changes what it chooses

    def __init__(self, cfg: FusionConfig) -> None:
        self.cfg = cfg
        self.p = float(cfg.p)

    @property
    def lam(self) -> float | None:
        """λ of the strategy (only the combined method has one)."""
        return None

    def choose(self, O: np.ndarray, ctx: FusionContext) -> Choice:  # pragma: no cover - abstract
        raise NotImplementedError


def _argmax(score: np.ndarray, ctx: FusionContext | None = None) -> int:
    """Best candidate; ties go to the first (the behaviours' preferred actions come first).

    With ``ctx.admissible`` only admissible candidates are considered (v = 0 always is).
    """
    if ctx is not None and ctx.admissible is not None:
        return int(np.argmax(np.where(ctx.admissible, score, -np.inf)))
    return int(np.argmax(score))


@register
class WeightedSum(FusionStrategy):
    """Eqs. 4.2–4.3: x* = argmax_x Σ w_i o_i(x), w the operator's weights on the simplex.

    Degenerate ends: a weight of 1 returns that behaviour's own best action; all
    active weights 0 fall back to equal weights.
    """

    name = "weighted-sum"

    def choose(self, O, ctx):
        score = ctx.weights @ O
        return Choice(_argmax(score, ctx), ctx.weights, score)


@register
class IntervalWeights(FusionStrategy):
    """Interval criterion weights (Steuer 1974): each w_i ranges over the operator's [low_i, high_i].

    The solutions are the weighted-sum maximisers for the weight vectors in the
    interval polytope W = {low ≤ w ≤ high, Σw = 1}; they are generated at W's
    vertices (the extreme weightings). One action is picked from them: the
    solution whose worst weighted score over all w ∈ W (a minimum of a linear
    function, so at a vertex) is highest. The weights reported are the vertex that
    produced that solution. Degenerate ends: intervals shrunk to points give the
    weighted sum; intervals [0, 1] make the solutions the behaviours' own optima
    and the pick the optimum that best satisfies the least satisfied behaviour.
    The score (heat map) is that worst-case weighted score, min_{w∈W} Σ w_i o_i(x).
    """

    name = "interval-weights"

    def __init__(self, cfg):
        super().__init__(cfg)
        self._cache: dict[tuple, np.ndarray] = {}

    def choose(self, O, ctx):
        key = (tuple(ctx.low), tuple(ctx.high))
        verts = self._cache.get(key)
        if verts is None:
            verts = self._cache[key] = interval_vertices(ctx.low, ctx.high)
        scores = verts @ O  # (M, N)
        worst = scores.min(axis=0)
        if ctx.admissible is not None:
            scores = np.where(ctx.admissible[None, :], scores, -np.inf)
        sols = np.argmax(scores, axis=1)  # one solution per vertex
        m = int(np.argmax(worst[sols]))
        return Choice(int(sols[m]), verts[m], worst)


@register
class GoalProgramming(FusionStrategy):
    """Eq. 4.4: x* = argmin_x Σ w_i |o_i(x) − o_i*|^p, 1 ≤ p ≤ ∞ (∞: max_i w_i|o_i − o_i*|).

    w are the operator's weights, o* the ideal point (default 1 per behaviour).
    With p = 1 and o* = 1 this is the weighted sum; larger p favours compromises
    that leave no behaviour far from its ideal; p = ∞ minimises the worst one.
    """

    name = "goal-programming"

    def choose(self, O, ctx):
        score = -goal_programming_cost(O, ctx.weights, ctx.ideal, self.p)
        return Choice(_argmax(score, ctx), ctx.weights, score)


@register
class Reliability(FusionStrategy):
    """Reliability analysis (eqs. 4.10–4.11): weights from the behaviours' activities.

    w_i = r_i / Σ r_j (the activities of :class:`ReliabilityEstimator`, which start
    at 0.5 and move towards 1 − the normalised spread of each behaviour's outputs);
    the action minimises Σ w_i |o_i(x) − o_i*|^p, which for p = 1 and o* = 1 is the
    chapter's weighted sum with activity weights. No operator input is used
    (robot-centred). All activities 0 fall back to equal weights.
    """

    name = "reliability"

    def choose(self, O, ctx):
        w = _normalise(ctx.activities)
        score = -goal_programming_cost(O, w, ctx.ideal, self.p)
        return Choice(_argmax(score, ctx), w, score)


@register
class Combined(FusionStrategy):
    """Eq. 4.12: min over x and w of λ Σ w_i|o_i(x) − o_i*|^p + (1 − λ) Σ |w_i − r̂_i|^p.

    r̂ = the activities normalised onto the simplex, w on the simplex within the
    operator's intervals. For 0 < λ < 1 the inner minimisation over w is solved
    exactly per candidate action (for p = 2 a projection of r̂ − λ·d/(2(1 − λ))
    onto the interval simplex; for other 1 < p < ∞ its optimality condition is
    solved by bisection) and the action with the lowest joint cost wins.
    Degenerate ends, as sarbot defines them:

    * λ = 1 (human-centred): the printed cost would let the minimisation put all
      weight on whichever behaviour happens to be satisfied best; instead the
      weights are the operator's, and the result equals ``goal-programming``.
    * λ = 0 (robot-centred): the first term vanishes and leaves x undetermined; we
      take the limit λ → 0⁺: w = r̂ (projected into the intervals) and x minimises
      Σ w_i|o_i(x) − o_i*|^p — equal to ``reliability`` whenever r̂ lies in the
      intervals (always with intervals [0, 1]).

    p must satisfy 1 < p < ∞ here (p = 1 makes the inner problem a linear program
    whose weights jump between vertices; p = ∞ is not separable).
    """

    name = "combined"
    uses_lambda = True

    def __init__(self, cfg):
        super().__init__(cfg)
        if not 1.0 < self.p < np.inf:
            raise ValueError(f"the combined strategy needs 1 < p < inf, got p = {self.p}")
        self._lam = float(cfg.lam)

    @property
    def lam(self) -> float:
        return self._lam

    def choose(self, O, ctx):
        lam, p = self._lam, self.p
        d = _deviation(O, ctx.ideal, p)  # (K, N)
        r = project_box_simplex(_normalise(ctx.activities), ctx.low, ctx.high)
        if lam >= 1.0:
            score = -(ctx.weights @ d)
            return Choice(_argmax(score, ctx), ctx.weights, score)
        if lam <= 0.0:
            score = -(r @ d)
            return Choice(_argmax(score, ctx), r, score)
        W = self.inner_weights(d, r, ctx.low, ctx.high)
        cost = lam * (W * d).sum(axis=0) + (1.0 - lam) * (np.abs(W - r[:, None]) ** p).sum(axis=0)
        score = -cost
        i = _argmax(score, ctx)
        return Choice(i, W[:, i].copy(), score)

    def inner_weights(self, d: np.ndarray, r: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
        """argmin_w λ Σ w_i d_i + (1 − λ) Σ |w_i − r_i|^p on the interval simplex, per column of d."""
        lam, p = self._lam, self.p
        c = (1.0 - lam) * p
        if p == 2.0:
            return project_box_simplex(r[:, None] - lam * d / c, low, high)
        q = 1.0 / (p - 1.0)
        lo, hi = low[:, None], high[:, None]
        t_lo = np.full(d.shape[1], -c - lam * d.max() - 1.0)
        t_hi = np.full(d.shape[1], c + 1.0)
        for _ in range(50):
            t = 0.5 * (t_lo + t_hi)
            g = lam * d + t[None, :]
            w = np.clip(r[:, None] - np.sign(g) * (np.abs(g) / c) ** q, lo, hi)
            big = w.sum(axis=0) > 1.0
            t_lo = np.where(big, t, t_lo)
            t_hi = np.where(big, t_hi, t)
        g = lam * d + (0.5 * (t_lo + t_hi))[None, :]
        return np.clip(r[:, None] - np.sign(g) * (np.abs(g) / c) ** q, lo, hi)


def _normalise(w: np.ndarray) -> np.ndarray:
    w = np.clip(np.asarray(w, dtype=float), 0.0, None)
    s = w.sum()
    return w / s if s > _EPS else np.full(w.shape, 1.0 / w.size)


# --------------------------------------------------------------------------- reliability analysis


class ReliabilityEstimator:
    """Activities of the behaviours from the stability of their outputs (eqs. 4.10–4.11).

    For each behaviour the last ``history`` preferred actions (v, α) are kept. The
    spread of output j is σ_j = min(1, std_window(ϖ_j) / spread_j) (the c_j of eq.
    4.10 is 1/spread_j: a standard deviation of ``spread_v_mps`` or
    ``spread_alpha_rad`` or more means no trust in that output). The target activity
    is the mean over the outputs of 1 − σ_j (the printed sum divided by the number
    of outputs, so it stays in [0, 1]); the activity starts at ``initial`` and is
    improved iteratively: r ← r + gain · (target − r). A behaviour keeps its activity
    while inactive and its history is cleared, so it restarts from fresh outputs.
    """

    def __init__(self, names: Sequence[str], history: int, gain: float, initial: float, spread_v_mps: float,
                 spread_alpha_rad: float):
        if not (spread_v_mps > 0 and spread_alpha_rad > 0):
            raise ValueError(f"spreads must be > 0, got {spread_v_mps}, {spread_alpha_rad}")
        if history < 2:
            raise ValueError(f"history must be >= 2 ticks, got {history}")
        if not 0 < gain <= 1:
            raise ValueError(f"gain must lie in (0, 1], got {gain}")
        self.names = tuple(names)
        self.h = int(history)
        self.gain = float(gain)
        self.scale = np.array([1.0 / spread_v_mps, 1.0 / spread_alpha_rad])
        self.activity = {n: float(initial) for n in self.names}
        self._hist: dict[str, list[tuple[float, float]]] = {n: [] for n in self.names}

    @classmethod
    def from_config(cls, names: Sequence[str], cfg: FusionConfig) -> "ReliabilityEstimator":
        """From a :class:`sarbot.config.FusionConfig` (``history``, ``reliability_*``, ``initial_activity``)."""
        return cls(names, cfg.history, cfg.reliability_gain, cfg.initial_activity, cfg.reliability_spread_mps,
                   cfg.reliability_spread_rad)

    def observe(self, outputs: Mapping[str, BehaviourOutput]) -> dict[str, float]:
        """Add this tick's preferred actions; return the updated activities."""
        for n in self.names:
            out = outputs.get(n)
            hist = self._hist[n]
            if out is None or not out.active or out.preferred is None:
                hist.clear()
                continue
            hist.append(out.preferred)
            if len(hist) > self.h:
                del hist[0]
            if len(hist) >= 2:
                sigma = np.minimum(1.0, self.scale * np.asarray(hist).std(axis=0))
                target = float(np.mean(1.0 - sigma))
                self.activity[n] += self.gain * (target - self.activity[n])
        return dict(self.activity)


# --------------------------------------------------------------------------- one fusion tick


@dataclass(frozen=True)
class FusionResult:
    """One fusion tick: the action and why.

    ``weights`` (on the simplex over the active behaviours, 0 for inactive ones),
    ``values`` each behaviour's objective o_i at the chosen action, ``shares`` each
    behaviour's share w_i·o_i / Σ_j w_j·o_j of the weighted attainment there,
    ``activities`` the reliability activities, ``reasons`` why a behaviour is
    inactive. ``score`` (n_v, n_alpha) is the strategy's fused score on the grid
    (higher = better) and ``objectives`` the behaviours' grid objectives, kept
    only when asked (heat maps).
    """

    v_mps: float
    alpha_rad: float
    strategy: str
    lam: float | None
    weights: dict[str, float]
    shares: dict[str, float]
    values: dict[str, float]
    activities: dict[str, float]
    active: dict[str, bool]
    reasons: dict[str, str]
    preferred: dict[str, tuple[float, float] | None]
    score: np.ndarray | None = field(default=None, repr=False)
    objectives: dict[str, np.ndarray] | None = field(default=None, repr=False)

    def as_dict(self) -> dict:
        """JSON-ready summary (no arrays)."""
        return {
            "v_mps": self.v_mps,
            "alpha_rad": self.alpha_rad,
            "strategy": self.strategy,
            "lambda": self.lam,
            "weights": self.weights,
            "shares": self.shares,
            "values": self.values,
            "activities": self.activities,
            "active": self.active,
            "reasons": self.reasons,
        }

    def to_msg(self, stamp_ns: int) -> FusedCommand:
        """The tick as it crosses to the console and the log: the action, weights, shares, strategy, λ."""
        return FusedCommand(v_mps=self.v_mps, alpha_rad=self.alpha_rad, strategy=self.strategy, lam=self.lam,
                            weights=dict(self.weights), shares=dict(self.shares), active=dict(self.active),
                            reasons=dict(self.reasons), stamp_ns=int(stamp_ns))


class BehaviourFusion:
    """Runs the behaviours, the reliability analysis and one strategy, tick by tick.

    ``tick(inputs, now_ns)`` takes a mapping behaviour name → its input (missing
    names are inactive) and returns a :class:`FusionResult`. With no active
    behaviour the action is (0, 0).
    """

    def __init__(self, grid: ActionGrid, behaviours: Sequence[Behaviour], strategy: FusionStrategy, cfg: FusionConfig | None = None):
        cfg = cfg or strategy.cfg
        self.grid = grid
        self.behaviours = list(behaviours)
        self.names = tuple(b.name for b in self.behaviours)
        if len(set(self.names)) != len(self.names):
            raise ValueError(f"behaviour names must be unique, got {self.names}")
        self.strategy = strategy
        self.cfg = cfg
        self.reliability = ReliabilityEstimator.from_config(self.names, cfg)
        self._w = np.array([cfg.weights.get(n, 0.0) for n in self.names])
        self._lo = np.array([cfg.intervals[n].low if n in cfg.intervals else 0.0 for n in self.names])
        self._hi = np.array([cfg.intervals[n].high if n in cfg.intervals else 1.0 for n in self.names])
        self._ideal = np.array([cfg.ideal.get(n, 1.0) for n in self.names])
        self._grid_v = np.repeat(grid.v, grid.n_alpha)
        self._grid_a = np.tile(grid.alpha, grid.n_v)

    def set_strategy(self, name: str, lam: float | None = None) -> None:
        """Switch the strategy (and λ) at run time, e.g. from the operator console.

        The reliability history and activities are kept, so the switch is smooth.
        """
        cfg = self.cfg if lam is None else FusionConfig.model_validate({**self.cfg.model_dump(), "lambda": lam})
        self.strategy = make_strategy(name, cfg)
        self.cfg = cfg

    def context(self, active: np.ndarray) -> FusionContext:
        """The operator's settings restricted to the active behaviours (boolean mask)."""
        lo, hi = self._lo[active], self._hi[active]
        if hi.sum() < 1.0 - 1e-9:  # inactive behaviours took mass the active ones may not hold
            hi = np.ones_like(hi)
        acts = np.array([self.reliability.activity[n] for n in self.names])[active]
        return FusionContext(
            names=tuple(np.array(self.names)[active]),
            weights=_normalise(self._w[active]),
            low=lo,
            high=hi,
            ideal=self._ideal[active],
            activities=acts,
        )

    def tick(self, inputs: Mapping[str, object], now_ns: int, keep_maps: bool = False, speed_limit=None) -> FusionResult:
        """One tick.

        ``speed_limit(alpha) -> v_max`` (m/s per direction, e.g.
        :meth:`sarbot.control.safety.SafetyLayer.speed_limits` bound to this tick's data)
        makes the directions in which the safety layer allows no speed at all
        inadmissible for v > 0 (turning in place stays possible), so the fusion does
        not keep choosing an action the safety layer will stop. Positive limits are
        left to the safety layer's cap: masking every candidate above them would make
        the slow but right action lose to standing still under go-to-goal's
        (v/v_max)² term. Without ``speed_limit`` every grid action is admissible."""
        outs = {b.name: b.update(inputs.get(b.name), now_ns) for b in self.behaviours}
        activities = self.reliability.observe(outs)
        active = np.array([outs[n].active for n in self.names])
        reasons = {n: outs[n].reason for n in self.names if not outs[n].active}
        preferred = {n: outs[n].preferred for n in self.names}
        zeros = {n: 0.0 for n in self.names}
        if not active.any():
            return FusionResult(0.0, 0.0, self.strategy.name, self.strategy.lam, zeros, dict(zeros), dict(zeros),
                                activities, dict(zip(self.names, active.tolist())), reasons, preferred)
        act_names = [n for n in self.names if outs[n].active]
        pv = np.array([outs[n].preferred[0] for n in act_names])
        pa = np.array([outs[n].preferred[1] for n in act_names])
        cand_v = np.concatenate([pv, self._grid_v])
        cand_a = np.concatenate([pa, self._grid_a])
        O = np.stack([np.concatenate([np.broadcast_to(outs[n].evaluate(pv, pa), pv.shape), outs[n].objective.ravel()])
                      for n in act_names])
        ctx = self.context(active)
        if speed_limit is not None:
            lim_grid = np.asarray(speed_limit(self.grid.alpha), dtype=float)
            lim = np.concatenate([np.asarray(speed_limit(pa), dtype=float).reshape(-1), np.tile(lim_grid, self.grid.n_v)])
            ok = (lim > 0.0) | (cand_v == 0.0)
            ctx = FusionContext(ctx.names, ctx.weights, ctx.low, ctx.high, ctx.ideal, ctx.activities, ok)
        ch = self.strategy.choose(O, ctx)
        i = ch.index
        vals = O[:, i]
        contrib = ch.weights * vals
        total = contrib.sum()
        shares = contrib / total if total > _EPS else np.full(len(act_names), 1.0 / len(act_names))
        weights, sh, values = dict(zeros), dict(zeros), dict(zeros)
        for k, n in enumerate(act_names):
            weights[n], sh[n], values[n] = float(ch.weights[k]), float(shares[k]), float(vals[k])
        score = objectives = None
        if keep_maps:
            k0 = len(act_names)
            score = ch.score[k0:].reshape(self.grid.shape).copy()
            objectives = {n: outs[n].objective for n in act_names}
        return FusionResult(float(cand_v[i]), float(cand_a[i]), self.strategy.name, self.strategy.lam, weights, sh,
                            values, activities, dict(zip(self.names, active.tolist())), reasons, preferred, score, objectives)


def fusion_from_config(cfg, strategy: str | None = None) -> BehaviourFusion:
    """A :class:`BehaviourFusion` with the three behaviours from a :class:`sarbot.config.ControlConfig`;
    ``strategy`` (a name) instead of ``cfg.fusion.strategy``, λ is ``cfg.fusion.lam``."""
    grid = ActionGrid.from_config(cfg.grid)
    fcfg = cfg.fusion
    name = strategy or fcfg.strategy
    return BehaviourFusion(grid, behaviours_from_config(grid, cfg), make_strategy(name, fcfg), fcfg)


__all__ = [
    "BEHAVIOUR_NAMES", "STRATEGIES", "BehaviourFusion", "Choice", "FusionContext", "FusionResult", "FusionStrategy",
    "ReliabilityEstimator", "fusion_from_config", "goal_programming_cost", "interval_vertices", "make_strategy",
    "project_box_simplex", "register",
]
