"""Real devices are optional: without their packages they fail with the package to install."""

from __future__ import annotations

import importlib.util

import pytest

from sctc.users import devices, make_user


@pytest.mark.parametrize(
    ("name", "package"), [("spacemouse", "pyspacemouse"), ("gamepad", "pygame")]
)
def test_missing_package_names_it(name, package):
    if importlib.util.find_spec(package) is not None:
        pytest.skip(f"{package} is installed")
    with pytest.raises(devices.DeviceError, match=f"pip install {package}"):
        make_user(f"device:{name}")


def test_unknown_device():
    with pytest.raises(devices.DeviceError, match="spacemouse"):
        devices.open_device("wiimote")
