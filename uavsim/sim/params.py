"""Physics parameter objects built from a :class:`Config` (one place for the mapping)."""

from __future__ import annotations

from uavsim.config.models import Config
from uavsim.physics.channel import ChannelModel, ChannelParams, make_channel_model
from uavsim.physics.energy import PropulsionParams


def propulsion_params(cfg: Config) -> PropulsionParams:
    e = cfg.energy
    return PropulsionParams(
        e.p_blade,
        e.p_induced,
        e.v0,
        e.u_tip,
        e.drag_ratio,
        e.air_density,
        e.solidity,
        e.rotor_area,
    )


def channel_params(cfg: Config) -> ChannelParams:
    c = cfg.channel
    return ChannelParams(
        rho=c.rho_lin,
        path_loss_exp=c.path_loss_exp,
        rician_k=c.rician_k,
        block_loss_db=c.block_loss_db,
        antennas_x=c.antennas_x,
        antennas_y=c.antennas_y,
    )


def channel_model(cfg: Config) -> ChannelModel:
    """The ``channel.model`` of ``cfg`` on its channel parameters and its own
    ``channel.options`` (UserError if unknown)."""
    return make_channel_model(cfg.channel.model, channel_params(cfg), cfg.channel.options)
