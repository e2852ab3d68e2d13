"""What every lmsim figure shares: the colour of each firmware state.

Part of lmsim (GPL-3).
"""

STATE_COLOURS = {
    "FOLLOW": "#2e7d32",
    "DETECT": "#f9a825",
    "AVOID": "#c62828",
    "RECOVER": "#6a1b9a",
    "SEARCH": "#ef6c00",
    "IDLE": "#9e9e9e",
}
