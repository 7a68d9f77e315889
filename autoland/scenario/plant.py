"""The scenario's plant section: the paper's linear transport model or a JSBSim aircraft
(the project's, a stock model or one of the user's), with its configuration checked against
the model file and the aircraft's declared envelope."""

from __future__ import annotations

import difflib
import functools
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, ValidationInfo, field_validator

from autoland.scenario.common import DENSITY_REF_MIN_FT, HEIGHT_MAX_FT, between
from autoland.scenario.common import Strict as _Strict

_DensityRef = between(DENSITY_REF_MIN_FT, HEIGHT_MAX_FT)


class LinearPlantConfig(_Strict):
    """The paper's linear transport model."""

    kind: Literal["linear"]
    density_ref_ft: _DensityRef = Field(
        750.0, description="altitude the h column of A is measured from [ft]")


@functools.lru_cache(maxsize=32)
def _names_property(model_file: str, prop: str) -> bool:
    """Whether the JSBSim model file names the property (read once a file and property: a
    campaign validates every member's plant)."""
    return prop in Path(model_file).read_text(errors="replace")


class JSBSimPlantConfig(_Strict):
    """A JSBSim aircraft: the project's own (``aircraft/<name>``), a stock model, or a
    user's from their own folder (``aircraft_dir``)."""

    kind: Literal["jsbsim"]
    stock: bool = False
    aircraft_dir: str | None = Field(
        None, description="a folder of JSBSim models (JSBSim's layout: <aircraft>/"
        "<aircraft>.xml, engines in its Engines folder) to fly a model of your own from; "
        "relative to the scenario file that names it")
    aircraft: Annotated[str, Field(min_length=1)] = Field(
        description="project model (transport, f16); with stock: true, a jsbsim model; "
        "with aircraft_dir, a model in that folder")
    cg_frac_cbar: Annotated[float, Field(ge=0.0, le=1.0)] | None = Field(
        None, description="cg position, fraction of the mean chord; default the model's; "
        "inside the aircraft's declared envelope (aircraft/<name>/envelope.yaml)")
    mass_lb: Annotated[float, Field(gt=0.0, le=2.0e6)] | None = Field(
        None, description="mass [lb]; default the model's; inside the aircraft's declared "
        "envelope (where the model can vary it)")
    flaps: Annotated[float, Field(ge=0.0, le=1.0)] | None = Field(
        None, description="flap command 0-1; default the model's approach setting")
    spoilers: Annotated[float, Field(ge=0.0, le=0.5)] | None = Field(
        None, description="spoiler position 0-0.5 the aircraft is trimmed and flies with in "
        "the air: the bias about which direct lift (autopilot.flare.lift) modulates them; "
        "needs a model with spoilers (fcs/spoiler-cmd-norm); default retracted")
    roll_spoilers: Annotated[float, Field(ge=0.0, le=1.0)] | None = Field(
        None, description="roll spoilers: each wing's spoilers move from their symmetric "
        "position by this much per unit of aileron (both normalized), up on the wing going "
        "down, within the symmetric position's room either way (the lift unchanged); needs a "
        "model with them (fcs/roll-spoiler-gain) and spoilers out (plant.spoilers) to act in "
        "the air; default none")
    gear_down: bool = True

    @field_validator("aircraft", mode="before")
    @classmethod
    def _name_as_written(cls, name):
        if isinstance(name, int) and not isinstance(name, bool):
            return str(name)          # `aircraft: 737`: YAML reads the name as a number
        return name

    @field_validator("aircraft")
    @classmethod
    def _aircraft_exists(cls, name: str, info: ValidationInfo) -> str:
        from autoland.aircraft import folder_aircraft, project_aircraft, stock_aircraft

        if "/" in name or "\\" in name or name.startswith("."):
            raise ValueError(f"{name!r}: an aircraft is a model name, not a path (a folder of "
                             "your own models goes in aircraft_dir)")
        stock, folder = info.data.get("stock", False), info.data.get("aircraft_dir")
        if folder is not None:
            names, where = folder_aircraft(folder), f"aircraft in {folder}"
        else:
            names = stock_aircraft() if stock else project_aircraft()
            where = "stock JSBSim aircraft" if stock else "project aircraft"
        if name not in names:
            near = difflib.get_close_matches(name, names, n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            shown = ", ".join(names if len(names) < 12 else names[:12] + ["..."]) or "none"
            raise ValueError(f"unknown {where} {name!r}{hint}; expected one of {shown}")
        return name

    @field_validator("aircraft_dir")
    @classmethod
    def _folder_exists(cls, folder: str | None, info: ValidationInfo) -> str | None:
        if folder is None:
            return None
        if info.data.get("stock"):
            raise ValueError("a model of your own (aircraft_dir) is not a stock model: "
                             "leave stock out")
        if not Path(folder).is_dir():
            raise ValueError(f"no such folder {folder!r}")
        return folder

    @field_validator("spoilers", "roll_spoilers")
    @classmethod
    def _model_has_spoilers(cls, value: float | None, info: ValidationInfo):
        from autoland.aircraft import aircraft_file
        from autoland.plants.jsbsim import properties as P

        name = info.data.get("aircraft")
        if not value or name is None:
            return value
        prop, what = ((P.SPOILER_CMD_NORM.name, "spoilers") if info.field_name == "spoilers"
                      else (P.ROLL_SPOILER_GAIN.name, "roll spoilers"))
        stock, folder = info.data.get("stock", False), info.data.get("aircraft_dir")
        path = aircraft_file(name, stock, Path(folder) if folder else None)
        if not _names_property(str(path), prop):
            raise ValueError(f"{'stock ' if stock else ''}{name} has no {what} "
                             f"({prop} is not in {path.name})")
        if info.field_name == "roll_spoilers" and not info.data.get("spoilers"):
            raise ValueError("roll spoilers move about the spoilers' symmetric position: they "
                             "need plant.spoilers above 0")
        return value

    @field_validator("cg_frac_cbar", "mass_lb")
    @classmethod
    def _inside_the_envelope(cls, value: float | None, info: ValidationInfo):
        from autoland.aircraft import aircraft_file
        from autoland.envelope import envelope_of, envelope_problem

        name = info.data.get("aircraft")
        if value is None or name is None:
            return value
        stock, folder = info.data.get("stock", False), info.data.get("aircraft_dir")
        envelope = envelope_of(aircraft_file(name, stock, Path(folder) if folder else None))
        problem = envelope_problem(envelope, info.field_name, value,
                                   f"{'stock ' if stock else ''}{name}",
                                   needs_property=folder is not None)
        if problem:
            raise ValueError(problem)
        return value


__all__ = ["JSBSimPlantConfig", "LinearPlantConfig"]
