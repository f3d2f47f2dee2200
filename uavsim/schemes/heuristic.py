"""The ``heuristic`` scheme (docs/model.md §8.8): a strong, learning-free baseline.

Plan once per episode (on its first slot, from ``sim.state``), from what a planner
knows: the layout, the UAV starts and the current urgency classes; never the fading.

1. **Clusters.** Capacity-constrained, urgency-weighted k-means of the UDs into N
   clusters (capacity K_n): k-means++ initialisation, then alternating a
   capacity-respecting assignment (:func:`scipy.optimize.linear_sum_assignment` on
   the centres replicated K_n times) with centre updates weighted by each UD's
   expected target rate.
2. **Hover points.** Each cluster gets a grid of candidate orbit centres around its
   centre at a few altitudes; candidates whose circling orbit would enter an obstacle
   volume or leave the area are rejected. A candidate's score is the *modelled* mean
   satisfaction of all UDs over the orbit, with the simulator's own association rule
   (greedy by large-scale gain, blockage included): an i.i.d. ZF model
   (SNR_k = p_k G_k (N_r − |C| + 1)/σ², water-filled p) screens every candidate, and
   the best few are scored again by Monte Carlo with the simulator's channel model
   (Rician UPA rows, ZF water-filling), drawn from the planner's own generator. The
   i.i.d. model ignores how correlated nearby UDs' line-of-sight steering vectors
   are and overrates crowded clusters, which the re-scoring corrects. The UAVs' hover
   points are chosen jointly by coordinate ascent (each UAV's candidates scored with the
   others fixed).
3. **Clusters → UAVs** by :func:`~scipy.optimize.linear_sum_assignment` on the
   distances from the UAV starts, so each UAV flies to a nearby hover point.

Fly, slot by slot, with a velocity-command controller a = (v_des − v)/δt (the
simulator projects a onto ‖a‖ ≤ a_max): a Lyapunov guidance vector field, evaluated
one slot ahead, leads each UAV onto a circle of radius R ≈ v*²/a_max around its hover
point and keeps it there at the energy-optimal speed v* (circling at ≈ 9.7 m/s
outlasts the 200 s episode; hovering dies at 145 s). In transit it flies at the fastest
speed up to the max-range speed that the battery can still afford until the end of
the episode, slowing towards the orbit. A UAV whose low-altitude path would cross an
(inflated) obstacle footprint climbs above H_obs first, holding back horizontally
while low; a short-range repulsion keeps UAVs apart, and commands are limited near the
box faces.
"""

from __future__ import annotations

import numpy as np
from scipy.cluster.vq import kmeans2
from scipy.optimize import linear_sum_assignment

from uavsim.config.models import Config, HeuristicConfig
from uavsim.physics.association import greedy_association, slot_layout
from uavsim.physics.beamformers import BeamSetup, zf_wf
from uavsim.physics.beamforming import water_filling_exact
from uavsim.physics.channel import draw_fading, link_geometry
from uavsim.physics.energy import energy_optimal_speed, propulsion_power
from uavsim.physics.geometry import (
    cylinder_signed_distance,
    los_blocked,
    rect_signed_distance,
    segment_obstacle_depths,
)
from uavsim.physics.rates import shannon_rate_mbps
from uavsim.physics.satisfaction import satisfaction
from uavsim.schemes.base import CostRate, Scheme, SchemeMeta, register
from uavsim.sim.params import propulsion_params
from uavsim.sim.phases import Links
from uavsim.sim.service import ServiceSetup, serve
from uavsim.sim.view import SimView

# Fixed choices of the method (not tuning):
SPARE_RING_M = 60.0  # m: radius of the ring of spare cluster centres when N > K
BRAKE_FRACTION = 0.5  # share of a_max a UAV budgets for braking (at walls, near footprints)
SPEED_GRID = 400  # speeds searched in [v*, v_max] for the max-range speed
TRANSIT_SPEED_GRID = 40  # speeds searched in [v*, v_range] for the transit speed
TIE_HEIGHT_M = 0.5  # m: two UAVs closer in height repel up/down by their index instead
PLAN_CACHE_SIZE = 256  # hover plans kept (per layout and urgency classes)


# The heuristic's tuning is the config's ``heuristic`` section (``--set heuristic.…``).
HeuristicParams = HeuristicConfig


# ----------------------------------------------------------------------------- planning
def expected_class_weights(
    urgency: np.ndarray, class_probs: np.ndarray, switch_prob: float, n_slots: int
) -> np.ndarray:
    """Episode-averaged probability of each UD's urgency class, (K,) int → (K, C).

    A UD keeps its class with probability (1 − p) per slot, else redraws from the class
    distribution π, so P(class at t) = (1−p)^t δ_current + (1 − (1−p)^t) π.
    """
    keep = float(np.mean((1.0 - switch_prob) ** np.arange(n_slots)))
    onehot = np.eye(len(class_probs))[urgency]
    return keep * onehot + (1.0 - keep) * class_probs[None, :]


def capacity_kmeans(
    xy: np.ndarray, weight: np.ndarray, n_clusters: int, capacity: int, seed: int, iters: int
) -> tuple[np.ndarray, np.ndarray]:
    """Capacity-constrained, weighted k-means.

    xy (K, 2) m, weight (K,) > 0. Returns (centres (n_clusters, 2) m, labels (K,) int,
    −1 for UDs left out when K > n_clusters·capacity). With fewer UDs than clusters,
    the spare centres are spread on a ring around the UDs' centroid.
    """
    K = len(xy)
    if n_clusters > K:
        centroid = xy.mean(axis=0)
        ang = 2 * np.pi * np.arange(n_clusters - K) / max(n_clusters - K, 1)
        spare = centroid + SPARE_RING_M * np.stack([np.cos(ang), np.sin(ang)], -1)
        return np.concatenate([xy, spare]), np.arange(K)
    centres, _ = kmeans2(xy, n_clusters, minit="++", rng=np.random.default_rng(seed))
    labels = -np.ones(K, dtype=int)
    for _ in range(iters):
        cost = np.sum((xy[:, None, :] - centres[None]) ** 2, axis=-1)  # (K, n_clusters)
        rows, cols = linear_sum_assignment(np.repeat(cost, capacity, axis=1))
        new = -np.ones(K, dtype=int)
        new[rows] = cols // capacity
        for c in range(n_clusters):
            m = new == c
            if np.any(m):
                centres[c] = np.average(xy[m], axis=0, weights=weight[m])
        if np.array_equal(new, labels):
            break
        labels = new
    return centres, labels


def orbit_is_clear(
    centres: np.ndarray,
    radius: float,
    margin: float,
    cylinders: np.ndarray,
    rects: np.ndarray,
) -> np.ndarray:
    """Whether discs of ``radius + margin`` around centres (P, 2) m miss every footprint
    (cylinders (I, 3), rects (J, 4)). Returns (P,) bool."""
    clear = np.ones(len(centres), dtype=bool)
    need = radius + margin
    if len(cylinders):
        clear &= np.all(cylinder_signed_distance(centres, cylinders) > need, axis=-1)
    if len(rects):
        clear &= np.all(rect_signed_distance(centres, rects) > need, axis=-1)
    return clear


class LinkModel:
    """Modelled mean satisfaction of one scenario's UDs for given UAV positions, with the
    simulator's association rule (greedy by large-scale gain, blockage included) and the
    episode-averaged urgency classes. Two rate models:

    * :meth:`iid_satisfaction`: fading-free, ZF gain g_k = G_k (N_r − |C| + 1) (its mean
      under i.i.d. Rayleigh fading), sum-rate water-filling. Cheap, but blind to the
      correlation of nearby UDs' line-of-sight steering vectors, so optimistic.
    * :meth:`mc_satisfaction`: the simulator's own channel model (``sim.channel``, the
      configured ``channel.model``; by default Rician rows with UPA steering and
      blockage) with ``samples`` fading draws from the model's *own* generator (never the
      simulator's), ZF water-filling beams, and the simulator's SINR, rate and
      satisfaction functions.

    Large-scale gains, which drive the association, come from ``sim.channel`` as well.
    """

    def __init__(self, sim: SimView, b: int, seed: int = 0):
        st, cfg = sim.state, sim.cfg
        assert st is not None
        self.sim, self.cfg = sim, cfg
        self.ud = st.ud[b]
        self.cylinders, self.rects = st.cylinders[b], st.rects[b]
        self.h_obs = cfg.obstacles.h_obs
        self.w = expected_class_weights(
            st.urgency[b], sim.class_probs, cfg.users.switch_prob, sim.n_slots
        )  # (K, C)
        self.seed = seed
        ch, bf = cfg.channel, cfg.beamforming
        zf = zf_wf(BeamSetup(sim.Nr, sim.cap, "exact", bf.tolerance, bf.regularization))
        self.service = ServiceSetup(
            sim.N, sim.cap, ch.p_max_w, ch.noise_w, ch.bandwidth_hz, False, sim.channel, zf
        )

    def links(self, pos: np.ndarray) -> Links:
        """pos (..., 3) m of single UAVs → their links to every UD, shapes (..., K)."""
        flat = pos.reshape(-1, 1, 3)
        dist, direction = link_geometry(flat, self.ud)
        blocked = los_blocked(flat, self.ud, self.cylinders, self.rects, self.h_obs)
        gain_db = self.sim.channel.large_scale_gain_db(dist, blocked)
        lead = pos.shape[:-1]
        return Links(
            dist.reshape(*lead, -1),
            direction.reshape(*lead, -1, 3),
            blocked.reshape(*lead, -1),
            gain_db.reshape(*lead, -1),
        )

    def _expected_sat(self, rate: np.ndarray) -> np.ndarray:
        """rate (..., K) Mbit/s → satisfaction (..., K) averaged over each UD's classes."""
        sim = self.sim
        f = satisfaction(rate[..., None], sim.lam, sim.target, self.cfg.users.shaping_c)
        return np.sum(f * self.w, axis=-1)

    def iid_satisfaction(self, links: Links) -> np.ndarray:
        """Links of all N UAVs, (..., N, K) → modelled mean satisfaction (...)."""
        sim, ch = self.sim, self.cfg.channel
        serving = greedy_association(links.gain_db, sim.cap)  # (..., K)
        member = serving[..., None, :] == np.arange(sim.N)[:, None]  # (..., N, K)
        load = member.sum(-1, keepdims=True)
        zf_gain = 10 ** (links.gain_db / 10) * np.maximum(sim.Nr - load + 1, 1)
        n_over_g = np.where(member, ch.noise_w / zf_gain, np.inf)
        p = water_filling_exact(n_over_g, ch.p_max_w)
        snr = np.sum(np.where(member, p / n_over_g, 0.0), axis=-2)  # (..., K)
        rate = shannon_rate_mbps(snr, ch.bandwidth_hz)
        return (self._expected_sat(rate) * (serving >= 0)).mean(-1)

    def mc_satisfaction(self, links: Links, samples: int, chunk: int = 512) -> np.ndarray:
        """Links (..., N, K) → Monte-Carlo mean satisfaction (...) over ``samples`` draws."""
        lead = links.dist.shape[:-2]
        flat = Links(*(x.reshape(-1, *x.shape[len(lead) :]) for x in links))
        out = [
            self._mc(Links(*(x[i : i + chunk] for x in flat)), samples)
            for i in range(0, len(flat.dist), chunk)
        ]
        return np.concatenate(out).reshape(lead)

    def _mc(self, links: Links, samples: int) -> np.ndarray:
        """Links (X, N, K) → (X,): the simulator's service (:func:`~uavsim.sim.service.serve`)
        of ``samples`` fading draws per configuration, with ZF water-filling beams and
        orthogonal spectrum whatever the config, scored at each UD's expected class."""
        sim = self.sim
        X, N, K = links.dist.shape
        # the same draws for every configuration (common random numbers): candidates
        # are compared on equal fading, so ranking noise stays small. One draw per beam
        # slot (the association below is the service's own), given to the slot's UD
        serving = greedy_association(links.gain_db, sim.cap)  # (X, K)
        idx, valid = slot_layout(serving, N, sim.cap)  # (X, N, cap)
        rng = np.random.default_rng(self.seed)
        per_slot = draw_fading(rng, (samples, *sim.channel.fading_shape(idx.shape[1:])))
        fading = np.zeros((samples, X, K, *per_slot.shape[3:]), dtype=per_slot.dtype)
        x_i, n_i, c_i = np.nonzero(valid)
        fading[:, x_i, idx[x_i, n_i, c_i]] = per_slot[:, n_i, c_i]
        flat = Links(*(np.broadcast_to(a, (samples, *a.shape)).reshape(samples * X, *a.shape[1:])
                       for a in links))  # fmt: skip
        out = serve(
            self.service, flat, flat.gain_db, np.ones((samples * X, N), dtype=bool),
            fading.reshape(samples * X, K, *per_slot.shape[3:]),
        )  # fmt: skip
        rate = shannon_rate_mbps(out.sinr_slot, sim.cfg.channel.bandwidth_hz)
        rate = rate.reshape(samples, X, N, sim.cap)
        f = satisfaction(rate[..., None], sim.lam, sim.target, self.cfg.users.shaping_c)
        s = np.sum(f * self.w[idx], axis=-1) * valid  # (S, X, N, cap)
        return s.sum((-1, -2)).mean(0) / sim.K


def orbit_points(centres: np.ndarray, radius: float, n: int) -> np.ndarray:
    """(..., 3) orbit centres → (n, ..., 3) points on the horizontal circles, same phase."""
    ang = 2 * np.pi * np.arange(n) / n
    off = np.stack([np.cos(ang), np.sin(ang), np.zeros(n)], -1) * radius  # (n, 3)
    return centres[None] + off.reshape(n, *([1] * (centres.ndim - 1)), 3)


def clear_altitude(cfg: Config, p: HeuristicParams) -> float:
    """Lowest altitude (m) counted as safely above the obstacles: H_obs + alt_margin, or
    halfway to H_max when H_obs is close to it."""
    h = cfg.obstacles.h_obs
    return h + min(p.alt_margin, 0.5 * (cfg.scene.h_max - h))


def candidate_altitudes(cfg: Config, p: HeuristicParams) -> np.ndarray:
    """A few orbit altitudes (m): low, below H_obs, just above the obstacles, and high."""
    s, h = cfg.scene, cfg.obstacles.h_obs
    lo, hi = s.h_min + p.altitude_edge, s.h_max - p.altitude_edge
    above = min(clear_altitude(cfg, p) + p.altitude_step, s.h_max - p.ceiling_margin)
    alts = [lo, 0.5 * (lo + h), above, 0.5 * (above + hi)]
    return np.unique(np.clip(alts, lo, max(hi, above)))


def candidate_grid(
    centre: np.ndarray, cfg: Config, p: HeuristicParams, cylinders: np.ndarray, rects: np.ndarray
) -> np.ndarray:
    """Feasible orbit centres (P, 3) m around a cluster centre (2,) m: the orbit stays
    inside the area and, below H_obs + alt_margin, clear of every footprint."""
    s, R = cfg.scene, p.orbit_radius
    off = np.arange(-p.grid_half, p.grid_half + 1e-9, p.grid_step)
    gx, gy = np.meshgrid(centre[0] + off, centre[1] + off, indexing="ij")
    xy = np.stack([gx.ravel(), gy.ravel()], -1)
    edge = R + p.boundary_margin
    inside = np.all((xy >= edge) & (xy <= np.array([s.x_max, s.y_max]) - edge), axis=-1)
    if not np.any(inside):  # tiny area: fall back to the middle
        xy = np.array([[0.5 * s.x_max, 0.5 * s.y_max]])
        inside = np.ones(1, dtype=bool)
    xy = xy[inside]
    clear = orbit_is_clear(xy, R, p.obstacle_margin, cylinders, rects)
    out = []
    for z in candidate_altitudes(cfg, p):
        ok = clear if z < clear_altitude(cfg, p) else np.ones(len(xy), bool)
        out.append(np.concatenate([xy[ok], np.full((ok.sum(), 1), z)], -1))
    cand = np.concatenate(out)
    if len(cand) == 0:  # every low orbit blocked and no high altitude: go as high as allowed
        cand = np.concatenate([xy, np.full((len(xy), 1), s.h_max - p.altitude_edge)], -1)
    return cand


def separated(cand: np.ndarray, others: np.ndarray, p: HeuristicParams) -> np.ndarray:
    """Candidates (P, 3) whose orbit keeps clear of the other UAVs' orbits (M, 3)."""
    if len(others) == 0:
        return np.ones(len(cand), dtype=bool)
    dxy = np.linalg.norm(cand[:, None, :2] - others[None, :, :2], axis=-1)
    dz = np.abs(cand[:, None, 2] - others[None, :, 2])
    apart = (dxy >= 2 * p.orbit_radius + p.uav_separation) | (dz >= p.vertical_separation)
    return np.all(apart, axis=-1)


def plan_hover_points(sim: SimView, b: int, p: HeuristicParams) -> np.ndarray:
    """Orbit centres (N, 3) m for scenario b, in cluster order (not yet matched to UAVs):
    the best, by modelled satisfaction, of ``restarts`` k-means seeds each refined by
    :func:`ascend`."""
    st = sim.state
    assert st is not None
    model = LinkModel(sim, b, p.seed)
    rate_weight = model.w @ sim.target  # expected target rate, Mbit/s
    best, best_score = np.empty((0, 3)), -np.inf
    for seed in range(p.seed, p.seed + max(p.restarts, 1)):
        centres, _ = capacity_kmeans(st.ud[b], rate_weight, sim.N, sim.cap, seed, p.kmeans_iters)
        hover, score = ascend(sim, b, model, centres, p)
        if len(best) == 0 or score > best_score:
            best, best_score = hover, score
    return best


def ascend(
    sim: SimView, b: int, model: LinkModel, centres: np.ndarray, p: HeuristicParams
) -> tuple[np.ndarray, float]:
    """Coordinate ascent from cluster centres (N, 2) m: each UAV in turn moves to its best
    candidate orbit around its cluster centre, the others fixed. Each candidate's orbit
    links are computed once (they do not depend on the other UAVs); only association and
    rates are re-evaluated. The current choice is always re-scored, so the modelled
    score never falls. Returns (orbit centres (N, 3) m, final modelled score)."""
    st, cfg = sim.state, sim.cfg
    assert st is not None
    cands = [candidate_grid(c, cfg, p, st.cylinders[b], st.rects[b]) for c in centres]
    links = [model.links(orbit_points(c, p.orbit_radius, p.n_orbit_samples)) for c in cands]
    # start from each cluster's candidate nearest its centre, at the middle altitude
    mid_z = 0.5 * (cfg.scene.h_min + cfg.scene.h_max)
    pick = [
        int(np.argmin(np.sum((c[:, :2] - ctr) ** 2, -1) + (c[:, 2] - mid_z) ** 2))
        for c, ctr in zip(cands, centres, strict=True)
    ]
    score = -np.inf
    for _ in range(p.ascent_sweeps):
        for n in range(sim.N):
            hover = np.stack([c[i] for c, i in zip(cands, pick, strict=True)])
            ok = np.flatnonzero(separated(cands[n], np.delete(hover, n, axis=0), p))
            if len(ok) == 0:
                continue
            scores = score_candidates(model, links, pick, n, ok, p)
            pick[n] = int(ok[np.argmax(scores)])
            score = float(np.max(scores))
    return np.stack([c[i] for c, i in zip(cands, pick, strict=True)]), score


def score_candidates(
    model: LinkModel,
    links: list[Links],
    pick: list[int],
    n: int,
    ok: np.ndarray,
    p: HeuristicParams,
) -> np.ndarray:
    """Modelled mean satisfaction (P,) of moving UAV n to each of its candidates ``ok``
    (P,) indices, the others staying at their ``pick``, averaged over the orbits.

    ``links[m]`` holds UAV m's candidate orbit links, shapes (M, P_m, K). The i.i.d.
    model screens every candidate; the best ``mc_top`` are scored again by Monte Carlo
    (the others get −inf).
    """

    def joint(sel: np.ndarray) -> Links:
        """Links (M, len(sel), N, K) with UAV n at its candidates ``sel``."""
        parts = []
        for m, lk in enumerate(links):
            take = sel if m == n else np.full(len(sel), pick[m])
            parts.append(Links(*(x[:, take] for x in lk)))
        return Links(*(np.stack(xs, axis=2) for xs in zip(*parts, strict=True)))

    score = model.iid_satisfaction(joint(ok)).mean(0)
    if p.mc_top > 0 and p.mc_samples > 0:
        top = np.argsort(-score, kind="stable")[: p.mc_top]
        current = np.flatnonzero(ok == pick[n])
        top = np.union1d(top, current)
        mc = model.mc_satisfaction(joint(ok[top]), p.mc_samples).mean(0)
        score = np.full(len(ok), -np.inf)
        score[top] = mc
    return score


def match_to_uavs(hover: np.ndarray, starts: np.ndarray) -> np.ndarray:
    """Reorder hover points (N, 3) so UAV n (starts (N, 3)) gets a nearby one (min total
    distance). Returns (N, 3)."""
    cost = np.linalg.norm(starts[:, None, :] - hover[None], axis=-1)
    rows, cols = linear_sum_assignment(cost)
    out = np.empty_like(hover)
    out[rows] = hover[cols]
    return out


# ------------------------------------------------------------------------------ flight
def guidance_field(d: np.ndarray, radius: float) -> np.ndarray:
    """Unit Lyapunov guidance field for a counter-clockwise circle of radius R.

    d (..., 2) m: offset of the UAV from the orbit centre. Far away it points at the
    centre, on the circle it is tangent, and it converges onto the circle from any
    point. Returns unit vectors (..., 2).
    """
    r = np.linalg.norm(d, axis=-1, keepdims=True)
    tangent = np.stack([-d[..., 1], d[..., 0]], -1)
    v = -(r**2 - radius**2) * d + 2 * r * radius * tangent
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    fallback = np.broadcast_to(np.array([1.0, 0.0]), v.shape)
    return np.where(norm > 1e-9, v / np.maximum(norm, 1e-9), fallback)


class HeuristicController:
    """Learning-free controller: plan at reset, then guidance-field flight (see module)."""

    def __init__(self, cfg: Config, params: HeuristicParams | None = None):
        """``params`` replaces the config's ``heuristic`` section (tests, studies)."""
        self.cfg = cfg
        self.prop = propulsion_params(cfg)
        self.v_star = energy_optimal_speed(self.prop, cfg.kinematics.v_max)
        p = params or cfg.heuristic
        # the orbit must be flyable at v*: centripetal v*²/R ≤ a_max, with headroom
        r_min = p.orbit_spare * self.v_star**2 / cfg.kinematics.a_max
        self.p = p.model_copy(update={"orbit_radius": max(p.orbit_radius, r_min)})
        grid = np.linspace(self.v_star, cfg.kinematics.v_max, SPEED_GRID)
        self.v_range = float(grid[np.argmin(propulsion_power(grid, self.prop) / grid)])
        self.hover: np.ndarray | None = None  # (B, N, 3) m, orbit centres
        self.planned: np.ndarray | None = None  # (B, N, 3) m, the same in cluster order
        self.orbiting: np.ndarray | None = None  # (B, N) bool, orbit phase latched
        self._cache: dict[bytes, np.ndarray] = {}  # layout and urgency → hover points
        self._cache_cfg: Config | None = None

    # ------------------------------------------------------------------ planning
    def reset(self, sim: SimView) -> None:
        """Forget the episode's plan. ``evaluate_controller`` calls this *before*
        ``sim.reset()``, when there is no state to plan from yet, so the plan is made
        on the first :meth:`act` of each episode (slot 0)."""
        self.hover = None
        self.orbiting = None
        if self._cache_cfg != sim.cfg:
            self._cache, self._cache_cfg = {}, sim.cfg

    def _plan(self, sim: SimView) -> None:
        """Hover points for every scenario, (B, N, 3) m. Hover points depend only on the
        layout and the urgency classes, so scenarios (and episodes) sharing them, as
        with the default fixed layout, share one plan; only the matching to the UAV
        starts is per scenario."""
        st = sim.state
        assert st is not None
        if self._cache_cfg != sim.cfg:
            self._cache, self._cache_cfg = {}, sim.cfg
        planned = np.empty((sim.B, sim.N, 3))
        for b in range(sim.B):
            key = b"".join(
                np.ascontiguousarray(a).tobytes()
                for a in (st.cylinders[b], st.rects[b], st.ud[b], st.urgency[b])
            )
            if key not in self._cache:
                if len(self._cache) >= PLAN_CACHE_SIZE:
                    self._cache.clear()
                self._cache[key] = plan_hover_points(sim, b, self.p)
            planned[b] = self.adjust_plan(self._cache[key], b)
        self.planned = planned  # (B, N, 3) in cluster order
        self.hover = np.stack([match_to_uavs(planned[b], st.q[b]) for b in range(sim.B)])
        self.orbiting = np.zeros((sim.B, sim.N), dtype=bool)

    def _rematch(self, sim: SimView) -> None:
        """``heuristic.rematch``: the hover points matched again to where the UAVs are
        now; a UAV given another point leaves its orbit phase. The matching then depends
        on the state alone, not on the starts (an expert whose labels a memoryless policy
        can learn)."""
        st = sim.state
        hover = np.stack([match_to_uavs(self.planned[b], st.q[b]) for b in range(sim.B)])
        moved = np.any(hover != self.hover, axis=-1)
        self.orbiting &= ~moved
        self.hover = hover

    def adjust_plan(self, hover: np.ndarray, b: int) -> np.ndarray:
        """Scenario b's hover points (N, 3) m in cluster order, before matching to the
        UAVs: a hook for controllers that refine the plan (schemes/plan_search.py)."""
        return hover

    # -------------------------------------------------------------------- flight
    def act(self, obs: np.ndarray, sim: SimView) -> np.ndarray:
        """The commanded velocities as actions of the configured motion mode, (B,
        action_size) in [−1, 1]: the accelerations towards them (docs/model.md §8.2), the velocities
        themselves (``velocity``) or the cruise command that flies them (``cruise``)."""
        st, cfg = sim.state, sim.cfg
        assert st is not None
        if self.hover is None or st.t == 0:
            self._plan(sim)
        elif self.p.rematch:
            self._rematch(sim)
        assert self.hover is not None and self.orbiting is not None
        v_des = self.desired_velocity(sim)
        out = np.zeros((sim.B, sim.action_layout.size))
        if cfg.action.motion:
            out[:, sim.action_layout.motion] = self._motion_action(v_des, sim).reshape(sim.B, -1)
        return np.clip(out, -1.0, 1.0)

    @staticmethod
    def _motion_action(v_des: np.ndarray, sim: SimView) -> np.ndarray:
        """The motion action (B, N, 3) whose flight follows v_des (B, N, 3) m/s: the
        inverse of the configured motion action (:meth:`MotionAction.command`)."""
        st = sim.state
        return sim.motion.command(st.q, st.v, v_des, st.failed)

    def desired_velocity(self, sim: SimView) -> np.ndarray:
        """Commanded velocities (B, N, 3) m/s from the state and the plan."""
        st, cfg, p = sim.state, sim.cfg, self.p
        assert st is not None and self.hover is not None and self.orbiting is not None
        R = p.orbit_radius
        # steer by the field one slot ahead: taken at the current point, the discrete
        # orbit settles well outside R (the velocity lags the turning field)
        d = st.q[..., :2] + p.lookahead * cfg.scene.dt * st.v[..., :2] - self.hover[..., :2]
        r = np.linalg.norm(d, axis=-1)
        self.orbiting |= np.abs(r - R) < p.arrive_tol
        speed = np.where(
            self.orbiting,
            self.v_star,
            np.minimum(
                self.transit_speed(sim, r),
                np.sqrt(self.v_star**2 + 2 * p.transit_decel * np.maximum(r - R, 0.0)),
            ),
        )
        vh = guidance_field(d, R) * speed[..., None]
        z_cmd, vh = self.altitude_command(sim, vh)
        # hold the altitude the UAV will have mid-slot: no overshoot (a plain P-law on
        # the current altitude overshoots by ~1 m at the gains that settle fast)
        z_mid = st.q[..., 2] + 0.5 * cfg.scene.dt * st.v[..., 2]
        vz = np.clip(p.kz * (z_cmd - z_mid), -p.vz_max, p.vz_max)
        v = np.concatenate([vh, vz[..., None]], -1)
        v = v + self.repulsion(sim)
        return self.limit_at_walls(sim, v)

    def transit_speed(self, sim: SimView, r: np.ndarray) -> np.ndarray:
        """Fastest transit speed (B, N) m/s in [v*, v_cap] the battery affords: flying the
        remaining distance at V, then circling at v* until T, must leave the reserve.
        v_cap is the max-range speed (min P(V)/V): above it each metre of transit costs
        more energy for little time saved."""
        st, cfg, p = sim.state, sim.cfg, self.p
        assert st is not None and self.hover is not None
        grid = np.linspace(self.v_star, self.v_range, TRANSIT_SPEED_GRID)
        dist = np.maximum(r - p.orbit_radius, 0.0) + np.abs(self.hover[..., 2] - st.q[..., 2])
        t_left = (sim.n_slots - st.t) * cfg.scene.dt
        t_fly = dist[..., None] / grid  # (B, N, G)
        p_star = propulsion_power(self.v_star, self.prop)
        need = propulsion_power(grid, self.prop) * t_fly + p_star * np.maximum(t_left - t_fly, 0.0)
        ok = st.energy[..., None] - need >= p.energy_reserve_j
        return np.where(ok, grid, self.v_star).max(-1)

    def altitude_command(self, sim: SimView, vh: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Target altitude (B, N) m and the horizontal velocity (B, N, 2), slowed while a
        low UAV climbs over an obstacle in its way."""
        st, cfg, p = sim.state, sim.cfg, self.p
        assert st is not None and self.hover is not None and self.orbiting is not None
        h_obs = cfg.obstacles.h_obs
        z_clear = clear_altitude(cfg, p)
        s = cfg.scene
        hi = max(
            s.h_max - p.altitude_edge, min(z_clear + p.altitude_step, s.h_max - p.ceiling_margin)
        )
        z_hover = self.hover[..., 2]
        z_cruise = np.clip(
            np.maximum(h_obs + p.cruise_clearance, z_hover), z_clear + p.altitude_step, hi
        )
        inflate = p.orbit_radius + p.obstacle_margin
        cyl = st.cylinders.copy()
        cyl[..., 2] += inflate
        rect = st.rects.copy()
        rect[..., 2:] += inflate
        # the simulator's own path check (segment_obstacle_depths), on the low horizontal
        # segment UAV → hover centre against the inflated footprints
        low_start = np.concatenate([st.q[..., :2], np.zeros_like(st.q[..., :1])], -1)
        low_end = np.concatenate([self.hover[..., :2], np.zeros_like(st.q[..., :1])], -1)
        cyl_d, rect_d = segment_obstacle_depths(low_start, low_end, cyl, rect, h_obs)
        path_blocked = np.any(cyl_d > 0, -1) | np.any(rect_d > 0, -1)  # (B, N)
        low_ok = ~path_blocked | self.orbiting
        z_cmd = np.where(low_ok, z_hover, z_cruise)
        # below the obstacle tops and not allowed low: hold back horizontally while climbing
        gap = self.footprint_gap(sim)
        climbing = ~low_ok & (st.q[..., 2] < 0.5 * (h_obs + z_clear))
        room = np.maximum(gap - p.footprint_standoff, 0.0)
        allowed = np.sqrt(2 * cfg.kinematics.a_max * BRAKE_FRACTION * room)
        sp = np.linalg.norm(vh, axis=-1)
        scale = np.where(climbing, np.minimum(1.0, allowed / np.maximum(sp, 1e-9)), 1.0)
        return z_cmd, vh * scale[..., None]

    @staticmethod
    def footprint_gap(sim: SimView) -> np.ndarray:
        """Horizontal distance (B, N) m from each UAV to the nearest footprint (inf if none)."""
        st = sim.state
        assert st is not None
        xy = st.q[..., :2]
        gap = np.full(xy.shape[:-1], np.inf)
        if st.cylinders.shape[1]:
            gap = np.minimum(gap, cylinder_signed_distance(xy, st.cylinders).min(-1))
        if st.rects.shape[1]:
            gap = np.minimum(gap, rect_signed_distance(xy, st.rects).min(-1))
        return gap

    def repulsion(self, sim: SimView) -> np.ndarray:
        """Velocity (B, N, 3) m/s pushing live UAVs apart below ``repulse_range``; mostly
        vertical (the higher UAV of a pair goes up) so orbits are barely disturbed."""
        st, p = sim.state, self.p
        assert st is not None
        N = st.q.shape[1]
        diff = st.q[:, :, None, :] - st.q[:, None, :, :]  # (B, N, N, 3)
        dist = np.linalg.norm(diff, axis=-1)
        alive = ~st.failed
        near = (
            (dist < p.repulse_range)
            & alive[:, :, None]
            & alive[:, None, :]
            & ~np.eye(N, dtype=bool)
        )
        strength = np.where(near, (p.repulse_range - dist) / p.repulse_range, 0.0)
        order = np.sign(np.arange(N)[:, None] - np.arange(N)[None, :]).astype(float)
        up = np.where(np.abs(diff[..., 2]) > TIE_HEIGHT_M, np.sign(diff[..., 2]), order)
        unit = diff / np.maximum(dist, 1e-9)[..., None]
        push = p.repulse_speed * unit
        push[..., 2] = p.repulse_speed * up
        return np.sum(strength[..., None] * push, axis=2)

    def limit_at_walls(self, sim: SimView, v: np.ndarray) -> np.ndarray:
        """Cap each commanded velocity component pointing at a box face (B, N, 3) m/s so
        that, after this slot's move q + (v + v′)δt/2, the UAV can still stop
        ``wall_margin`` short of the face decelerating at a = BRAKE_FRACTION·a_max:
        v′δt/2 + v′²/(2a) ≤ room."""
        st, cfg = sim.state, sim.cfg
        assert st is not None
        a, dt, margin = BRAKE_FRACTION * cfg.kinematics.a_max, cfg.scene.dt, self.p.wall_margin
        v_now = st.v

        def cap(room: np.ndarray) -> np.ndarray:
            room = np.maximum(room, 0.0)
            return a * (-0.5 * dt + np.sqrt(0.25 * dt * dt + 2.0 * room / a))

        up = cap(sim.hi - margin - st.q - 0.5 * dt * np.maximum(v_now, 0.0))
        down = cap(st.q - sim.lo - margin + 0.5 * dt * np.minimum(v_now, 0.0))
        return np.clip(v, -down, up)


register(
    Scheme(
        "heuristic",
        "Capacity-constrained urgency-weighted k-means hover points scored by modelled "
        "link quality incl. blockage, circled at the energy-optimal speed; ZF water-filling.",
        patch={"action": {"association": "gain"}},
        controller=HeuristicController,
        meta=SchemeMeta("#ff7f0e", "<", "beyond", 5),
        cost=CostRate(plans=True),
    )
)
