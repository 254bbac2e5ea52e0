"""wheelrail — Python interface to libwr: vertical wheel-rail dynamics on a
periodically supported Timoshenko rail with rail dampers.

    import wheelrail as wr
    track = wr.Track.paper(pad="stiff", bay=0.544, dampers=True)
    G = track.receptance(x=0.272, xi=0.272, f_hz=[100, 1000])   # m/N

SI units throughout, downward-positive displacements and forces, exp(+i w t).
"""
from ._native import version
from .errors import (WrError, WrIOError, WrMemoryError, WrRuntimeError, WrSingularError,
                     WrValueError)
from .laws import Law
from .track import Attachment, Rail, Track, free_receptance
from .green import Green, Kernel, KernelWaves, green_time
from .contact import Result, Wheel, damper_attenuation, kernel, kernel_from_table
from .roughness import Roughness
from .defects import (DippedJoint, LocalDip, MeasuredProfile, RailStep, Source, SourceSum,
                      TableSource, WheelFlat)
from . import defects
from . import sourcekinds
# the classes the source table adds (wr.Corrugation, wr.WheelPolygon, ...)
globals().update({c.__name__: c for c in defects.CLASSES.values()})
from .vehicle import Vehicle
from . import multiwheel_linear
from . import spectra
from . import impactref
from .finite import FiniteTrack
from .decay import DecayRate, Propagation, iso3095_decay_limit
from . import decay
# internals, kept as attributes for old code (wr.checks, wr.train, wr.TableSource, ...) but
# not in __all__, which lists the user API
from . import atomicfile, checks, memory
from .memory import memory_limit, set_memory_limit
from .sweep import Case, CaseFailure, CaseResult, Excitation, SweepError, TrackSpec, sweep
from .train import KernelSet, TrainResult
from . import train
from .simulation import simulate  # the one entry point: dispatches on what it is given
from .stretch_run import StretchResult  # registers wr.simulate(FiniteTrack, ...)
from .features import receptance_features
from .sensitivity import Sensitivity, sensitivity
from .damping_fit import DampingFit, fit_damping
from .errors import NotPassiveWarning, SelfExcitedWarning, StabilityWarning
from .calibrate import (DecayRateData, FeatureData, FitResult, FitWarning, IdentifiabilityWarning,
                        ReceptanceData, fit_track)
from .noise import NoiseResult, NoiseSettings, WheelModel, rolling_noise
from .roughness_spectra import RoughnessSpectrum
from .noise_sweep import NoiseCase
from . import critical, finitefile, provided, trackfile, vehiclefile

# The bodies of the lower classes' file and analysis methods (Track.from_toml,
# track.decay_rate, FiniteTrack.from_toml, Vehicle.to_toml, ...), which live in
# higher layers: offered once, here, where every layer is loaded.
for _name, _body in {"load_track": trackfile.load_track, "dump_track": trackfile.dump_track,
                     "finite_from_periodic": FiniteTrack.from_periodic,
                     "decay_rate": decay.decay_rate, "propagation": decay.propagation,
                     "critical_speed": critical.critical_speed,
                     "load_layout": finitefile.load_layout,
                     "load_vehicle": vehiclefile.load_vehicle,
                     "dump_vehicle": vehiclefile.dump_vehicle}.items():
    provided.offer(_name, _body)
del _name, _body

__version__ = version()

__all__ = [
    "Attachment", "Law", "Rail", "Track", "free_receptance", "version", "__version__",
    "Green", "Kernel", "KernelWaves", "green_time", "kernel",
    "Result", "StretchResult", "Wheel", "damper_attenuation", "kernel_from_table", "simulate",
    "Roughness", "spectra", "impactref",
    "WheelFlat", "DippedJoint", "RailStep", "LocalDip", "MeasuredProfile", "Source", "SourceSum",
    "defects", "sourcekinds",
    *[c.__name__ for c in defects.CLASSES.values()
      if c.__name__ not in ("WheelFlat", "DippedJoint", "RailStep", "LocalDip", "MeasuredProfile")],
    "Vehicle", "multiwheel_linear", "KernelSet", "TrainResult",
    "FiniteTrack",
    "DecayRate", "Propagation", "iso3095_decay_limit", "decay",
    "memory_limit", "set_memory_limit",
    "Case", "CaseFailure", "CaseResult", "Excitation", "SweepError", "TrackSpec", "sweep",
    "receptance_features", "Sensitivity", "sensitivity", "DampingFit", "fit_damping",
    "StabilityWarning", "NotPassiveWarning", "SelfExcitedWarning",
    "fit_track", "FitResult", "ReceptanceData", "DecayRateData", "FeatureData",
    "FitWarning", "IdentifiabilityWarning",
    "rolling_noise", "NoiseResult", "NoiseSettings", "WheelModel", "RoughnessSpectrum", "NoiseCase",
    "WrError", "WrValueError", "WrMemoryError", "WrSingularError", "WrRuntimeError", "WrIOError",
]
