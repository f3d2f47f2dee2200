"""Pure-numpy physics of uavsim: geometry, kinematics, energy, channel, beamforming,
association and satisfaction. Functions take explicit arrays (batched over leading axes)
and, where random, an explicit ``np.random.Generator``. Nothing here imports gymnasium,
stable-baselines3 or matplotlib."""

from uavsim.physics.association import greedy_association, slot_layout
from uavsim.physics.beamforming import (
    equal_beams,
    equal_ones_beams,
    free_beams,
    steered_free_beams,
    water_filling,
    water_filling_bisection,
    water_filling_exact,
    zf_precoder,
    zf_water_filling,
)
from uavsim.physics.channel import (
    CHANNEL_MODELS,
    ChannelModel,
    ChannelParams,
    RicianUPA,
    channel_rows,
    draw_fading,
    draw_fading_streams,
    large_scale_gain_db,
    link_geometry,
    make_channel_model,
    register_channel_model,
    upa_steering,
)
from uavsim.physics.energy import (
    PropulsionParams,
    climb_power,
    energy_optimal_speed,
    propulsion_power,
)
from uavsim.physics.geometry import (
    box_overshoot,
    cylinder_signed_distance,
    los_blocked,
    obstacle_depths,
    rect_signed_distance,
)
from uavsim.physics.kinematics import step_kinematics
from uavsim.physics.rates import downlink_sinr, received_power, shannon_rate_mbps
from uavsim.physics.satisfaction import satisfaction

__all__ = [
    "CHANNEL_MODELS",
    "ChannelModel",
    "ChannelParams",
    "PropulsionParams",
    "RicianUPA",
    "box_overshoot",
    "channel_rows",
    "climb_power",
    "cylinder_signed_distance",
    "downlink_sinr",
    "draw_fading",
    "draw_fading_streams",
    "energy_optimal_speed",
    "equal_beams",
    "equal_ones_beams",
    "free_beams",
    "greedy_association",
    "large_scale_gain_db",
    "link_geometry",
    "los_blocked",
    "make_channel_model",
    "obstacle_depths",
    "propulsion_power",
    "received_power",
    "rect_signed_distance",
    "register_channel_model",
    "satisfaction",
    "shannon_rate_mbps",
    "slot_layout",
    "steered_free_beams",
    "step_kinematics",
    "upa_steering",
    "water_filling",
    "water_filling_bisection",
    "water_filling_exact",
    "zf_precoder",
    "zf_water_filling",
]
