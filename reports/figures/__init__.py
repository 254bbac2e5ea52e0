"""Figure functions of the paper report, one module per figure group.
Importing this package registers every figure (reports.registry)."""
from . import (causal, decay_rate, defects, explain, multiwheel, random_roughness, readings,  # noqa: F401
               roughness, speed_study, steady_state, track_response)
from . import noise  # noqa: F401
from . import stretch  # noqa: F401
