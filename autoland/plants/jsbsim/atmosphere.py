"""A runway's elevation flown through the atmosphere rather than the terrain.

JSBSim 1.3.3 evaluates its MIL-F-8785C turbulence at the altitude above sea level
(``FGWinds::Run`` passes ``AltitudeASL``), while the specification's low-altitude model
(below 1000 ft, its scale lengths and intensities set by the wind at 20 ft) is a function of
the height above the ground. Over a runway 2000 ft or more above sea level JSBSim therefore
flies its high-altitude turbulence all the way to the ground: 6-10 ft/s, scale length
1750 ft, whatever the wind at 20 ft.

So the plant places every runway at sea level and gives the air the runway's elevation: a
temperature bias and a sea-level pressure such that the temperature, pressure and density
at height h above the runway are the 1976 Standard Atmosphere's at the elevation plus h
(exact in the troposphere: a linear temperature and a hydrostatic pressure through the
same lapse rate). Speeds of sound, calibrated airspeed and pressure altitude follow from
them; gravity is the sea-level value (0.05 % more than at 5000 ft).
"""

from __future__ import annotations

from autoland.plants.jsbsim import properties as P

T0_R = 518.67                 # sea-level temperature [R]
P0_PSF = 2116.228             # sea-level pressure [lbf/ft^2]
LAPSE_R_PER_FT = 0.00356616   # tropospheric lapse rate [R/ft] (6.5 K/km)
EXPONENT = 5.2558770          # g0 / (lapse rate * R), 1976 Standard Atmosphere
R0_FT = 20855531.5            # the geopotential reference radius (6356.766 km) [ft]
TROPOPAUSE_FT = 36089.24      # geopotential [ft]
RANKINE_PER_KELVIN = 1.8


def standard_day_at(elevation_ft: float) -> tuple[float, float]:
    """The 1976 Standard Atmosphere's temperature [R] and pressure [lbf/ft^2] at the
    geometric ``elevation_ft`` (troposphere only)."""
    h_geopotential_ft = R0_FT * elevation_ft / (R0_FT + elevation_ft)
    if not -5000.0 <= h_geopotential_ft <= TROPOPAUSE_FT:
        raise ValueError(f"elevation {elevation_ft} ft is outside the troposphere")
    t_r = T0_R - LAPSE_R_PER_FT * h_geopotential_ft
    return t_r, P0_PSF * (t_r / T0_R) ** EXPONENT


def raise_the_air(cache, elevation_ft: float, isa_dev_k: float = 0.0) -> None:
    """Set JSBSim's atmosphere so that, over a sea-level runway, it is the air over one at
    ``elevation_ft`` on a day ``isa_dev_k`` (K) warmer than the standard day at every
    height, the runway's pressure the standard day's there (its pressure altitude is its
    elevation); before ``run_ic``: the trim's airspeeds see it."""
    if elevation_ft == 0.0 and isa_dev_k == 0.0:
        return
    t_r, p_psf = standard_day_at(elevation_ft)
    cache.set(P.DELTA_T_R, t_r + RANKINE_PER_KELVIN * isa_dev_k - T0_R)
    cache.set(P.P_SL_PSF, p_psf)
