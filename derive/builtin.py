"""The built-in systems, listed once: `make derive` derives them and writes this list into
generated/index.json, which the runtime, the sweeps and the command line read."""

from __future__ import annotations

# (name, module under derive/models defining `system`, aliases on the command line)
FULL = (("pd", "pd", ()), ("model_based", "model_based", ("model",)))
# (folder, name of the full system, module defining slow_flow(variant), variant)
SLOW_FLOWS = (
    ("pd_slowflow_paper", "pd", "pd_mms", "paper"),
    ("pd_slowflow_consistent", "pd", "pd_mms", "consistent"),
    ("model_slowflow_paper", "model_based", "model_based_mms", "paper"),
    ("model_slowflow_consistent", "model_based", "model_based_mms", "consistent"),
)
DEFAULT_VARIANT = "paper"


def index(descriptions: dict) -> dict:
    """The registry written to generated/index.json; `descriptions`: folder -> the system's description."""
    return {
        "generated_by": "make derive (robochaos.derive, from derive/builtin.py); do not edit",
        "systems": [
            {
                "name": name,
                "folder": name,
                "aliases": list(aliases),
                "description": descriptions[name],
                "default_slow_flow": DEFAULT_VARIANT,
                "slow_flows": {variant: folder for folder, of, _, variant in SLOW_FLOWS if of == name},
            }
            for name, _, aliases in FULL
        ],
    }
