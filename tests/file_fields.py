"""The case fields that name a file, shared by the file-reference tests of the case and the page."""

STRING = [{"kind": "drill_collar", "length": 100, "od": 0.2, "id": 0.07}]
#: every field that names a file, with the smallest case section that holds it
FIELDS = {
    "wellbore.survey_file": lambda x: {"wellbore": {"survey_file": x}},
    "wellbore.caliper.log": lambda x: {"wellbore": {"caliper": {"log": x, "curve": "cal"}}},
    "sweep.wob.log": lambda x: {"sweep": {"depths": [100], "wob": {"log": x, "curve": "wob"}}},
    "sweep.rpm.log": lambda x: {"sweep": {"depths": [100], "rpm": {"log": x, "curve": "rpm"}}},
    "window.log": lambda x: {"window": {"log": x}},
    "simulation.torque_on_bit.file": lambda x: {
        "simulation": {"torque_on_bit": {"model": "series", "file": x}}
    },
}
