"""One slot of service: association → channel rows → beams → SINR → rate (docs/model.md §8.4–8.5).

:func:`serve` is a pure function of the links, the slot's fading, which UAVs are alive
and the association scores. The simulator calls it every slot; the heuristic's planner
calls it to score candidate orbits by Monte Carlo (with its own fading and beamformer),
so planner and simulator cannot drift apart. Satisfaction is left to the caller: the
simulator scores each UD's class of the slot, the planner its expected class.

Shapes: B scenarios (one leading batch axis), N UAVs, K UDs, K_n = capacity beam slots
per UAV, N_r antennas. Units: m, W, Mbit/s.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from uavsim.physics.association import greedy_association, slot_layout
from uavsim.physics.beamformers import Beamformer, BeamInputs
from uavsim.physics.channel import ChannelModel
from uavsim.physics.rates import beam_slot_sinr, received_power, shannon_rate_mbps
from uavsim.sim.phases import Links


class ServiceSetup(NamedTuple):
    """What :func:`serve` is built on (fixed for a configuration)."""

    n_uavs: int
    capacity: int  # K_n
    p_max_w: float  # W per UAV
    noise_w: float  # W, σ² over the band
    bandwidth_hz: float
    shared: bool  # co-channel spectrum: the other UAVs' beams interfere
    channel: ChannelModel
    beamformer: Beamformer


class SlotService(NamedTuple):
    serving: np.ndarray  # (B, K) int, serving UAV or −1
    ud_idx: np.ndarray  # (B, N, K_n) int, the UD in each beam slot (0 where invalid)
    valid: np.ndarray  # (B, N, K_n) bool
    H_slots: np.ndarray  # (B, N, K_n, N_r) channel rows of each slot's UD
    W: np.ndarray  # (B, N, N_r, K_n) precoders
    sinr_slot: np.ndarray  # (B, N, K_n) SINR of each slot's UD (any value where invalid)
    rate: np.ndarray  # (B, K) Mbit/s, 0 for unserved UDs


def serve(
    setup: ServiceSetup,
    links: Links,
    scores: np.ndarray,
    alive: np.ndarray,
    fading: np.ndarray,
    targets: np.ndarray | None = None,
    action: np.ndarray | None = None,
) -> SlotService:
    """The slot's service of every UD.

    links: (B, N, K) link state; scores: (B, N, K) association scores (greedy by
    descending score under capacity, never to a failed UAV); alive: (B, N) bool;
    fading: the CN(0, 1) draws of the channel model, one per UD (B, K, …), given to its
    serving link, or with shared spectrum one per link (B, N, K, …); targets: (B, K)
    Mbit/s target rate of each UD (for a beamformer that needs the target SNRs); action:
    (B, ·) the beamformer's own part of the action, if it reads one."""
    serving, ud_idx, valid = associate(setup, scores, alive)
    H_slots, H_all = slot_rows(setup, links, serving, ud_idx, fading)
    W = beams(setup, links, ud_idx, valid, H_slots, alive, targets, action)
    sinr_slot, rate = slot_rates(setup, serving, ud_idx, valid, H_slots, H_all, W)
    return SlotService(serving, ud_idx, valid, H_slots, W, sinr_slot, rate)


def associate(
    setup: ServiceSetup, scores: np.ndarray, alive: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Serving UAV of each UD (B, K), −1 unserved, and each UAV's beam slots (B, N, K_n):
    the UD in each (0 where invalid) and whether it holds one."""
    serving = greedy_association(scores, setup.capacity, alive)
    ud_idx, valid = slot_layout(serving, setup.n_uavs, setup.capacity)
    return serving, ud_idx, valid


def slot_rows(
    setup: ServiceSetup, links: Links, serving: np.ndarray, ud_idx: np.ndarray, fading: np.ndarray
) -> tuple[np.ndarray, np.ndarray | None]:
    """Channel rows of each beam slot's UD to its serving UAV (B, N, K_n, N_r) and, with
    shared spectrum, of every link (B, N, K, N_r), else None. With orthogonal spectrum
    only the serving link of each UD is ever used, so the fading of one link is drawn per
    UD (``fading`` (B, K, …)) and given to that link: the same law as drawing every link,
    at 1/N of the cost, and still independent of the actions."""
    B, _, K = links.dist.shape
    b_col, k_row = np.arange(B)[:, None], np.arange(K)[None, :]
    srv = np.maximum(serving, 0)  # unserved UDs read UAV 0 (never used)
    rows = setup.channel.channel_rows
    H_all = None
    if setup.shared:
        H_all = rows(links.dist, links.direction, links.blocked, fading)
        H_srv = H_all[b_col, srv, k_row]
    else:
        own = (b_col, srv, k_row)
        H_srv = rows(links.dist[own], links.direction[own], links.blocked[own], fading)
    return H_srv[b_col[..., None], ud_idx], H_all  # row s of UAV n: its s-th UD's


def beams(
    setup: ServiceSetup,
    links: Links,
    ud_idx: np.ndarray,
    valid: np.ndarray,
    H_slots: np.ndarray,
    alive: np.ndarray,
    targets: np.ndarray | None,
    action: np.ndarray | None,
) -> np.ndarray:
    """Each UAV's precoder (B, N, N_r, K_n) by the setup's beamformer, given what it
    says it needs (line-of-sight steering, target SNRs)."""
    bf = setup.beamformer
    steering = snr = None
    if bf.needs_steering:  # geometry only: the slot links' line of sight
        b_3d = np.arange(len(ud_idx))[:, None, None]
        direction = links.direction[b_3d, np.arange(setup.n_uavs)[:, None], ud_idx]
        steering = setup.channel.steering(direction)
    if bf.needs_snr:
        t = np.take_along_axis(targets[:, None], ud_idx, axis=-1)
        snr = 2.0 ** (t * 1e6 / setup.bandwidth_hz) - 1.0
    p_max = np.where(alive, setup.p_max_w, 0.0)
    return bf(BeamInputs(H_slots, valid, p_max, setup.noise_w, steering, snr, action))


def slot_rates(
    setup: ServiceSetup,
    serving: np.ndarray,
    ud_idx: np.ndarray,
    valid: np.ndarray,
    H_slots: np.ndarray,
    H_all: np.ndarray | None,
    W: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """SINR of each beam slot's UD (B, N, K_n) and rate of each UD (B, K) Mbit/s, 0 for
    unserved UDs. Computed per beam slot: the UD in slot s of UAV n receives row s of
    that UAV's |H_slots W|², its own beam on the diagonal; with shared spectrum every
    other UAV's beams interfere (rows of ``H_all``)."""
    B, K = serving.shape
    b_col, k_row = np.arange(B)[:, None], np.arange(K)[None, :]
    rx_other: np.ndarray | float = 0.0
    if H_all is not None:
        srv = np.maximum(serving, 0)
        rx_all = (received_power(H_all, W)).sum(-1)  # (B, N, K)
        other_ud = rx_all.sum(1) - rx_all[b_col, srv, k_row]
        rx_other = other_ud[b_col[..., None], ud_idx]  # (B, N, K_n)
    sinr_slot = beam_slot_sinr(H_slots, W, setup.noise_w, rx_other)
    sinr = np.zeros((B, K))
    b_i, n_i, s_i = np.nonzero(valid)
    sinr[b_i, ud_idx[b_i, n_i, s_i]] = sinr_slot[b_i, n_i, s_i]
    return sinr_slot, shannon_rate_mbps(sinr, setup.bandwidth_hz)
