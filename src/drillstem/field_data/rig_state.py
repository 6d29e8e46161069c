"""Re-export of ``well.rig_state`` while its importers move (the rules live in ``well``)."""

from ..well.rig_state import (  # noqa: F401
    DRILLING_STATES,
    STATES,
    RigStates,
    RigStateThresholds,
    detect_rig_states,
    parse_states,
    state_labels,
)
