"""Type stub of the kicktrack extension module (python/*.cpp; docs/python.md)."""

import os
from typing import Any, Mapping, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt
import pandas as pd

__version__: str

PathLike = Union[str, os.PathLike]
ArrayLike = npt.ArrayLike

class InputError(ValueError):
    """Bad input; the message is the command line's. file/line/sample say where, or are None."""

    file: Optional[str]
    line: Optional[int]
    sample: Optional[int]

class Recording:
    """One IMU recording in SI units, sensor frame."""

    def __init__(
        self,
        t_s: ArrayLike,
        accel_mps2: ArrayLike,
        gyro_radps: ArrayLike,
        high_g_accel_mps2: Optional[ArrayLike] = None,
        *,
        accel_range_g: Optional[float] = None,
        gyro_range_dps: Optional[float] = None,
        high_g_range_g: Optional[float] = None,
        rate_hz: Optional[float] = None,
        sample_timing: Optional[str] = None,
        sensor_delay_s: Optional[float] = None,
        source: Optional[str] = None,
    ) -> None: ...
    @property
    def t_s(self) -> npt.NDArray[np.float64]: ...
    @property
    def accel_mps2(self) -> npt.NDArray[np.float64]: ...
    @property
    def gyro_radps(self) -> npt.NDArray[np.float64]: ...
    @property
    def high_g_accel_mps2(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def rate_hz(self) -> float: ...
    @property
    def source(self) -> str: ...
    @property
    def format(self) -> str: ...
    @property
    def accel_full_scale_mps2(self) -> Optional[float]: ...
    @property
    def gyro_full_scale_radps(self) -> Optional[float]: ...
    @property
    def sample_timing(self) -> str: ...
    @property
    def sensor_delay_s(self) -> float: ...
    @property
    def warnings(self) -> list[dict[str, Any]]: ...
    def to_pandas(self) -> pd.DataFrame: ...
    def __len__(self) -> int: ...

class Result:
    """One analysis (kicktrack.analyze) or the simulator's truth."""

    @property
    def method(self) -> str: ...
    @property
    def frame(self) -> str: ...
    @property
    def sample_rate_hz(self) -> float: ...
    @property
    def trajectory(self) -> np.ndarray:
        """(N,) structured: t_s, x_m, y_m, z_m, vx_mps, vy_mps, vz_mps."""
    def to_pandas(self) -> pd.DataFrame: ...
    @property
    def attitude(self) -> Optional[np.ndarray]:
        """(N,) structured: qw, qx, qy, qz, or None."""
    @property
    def t_s(self) -> npt.NDArray[np.float64]: ...
    @property
    def p_world_m(self) -> npt.NDArray[np.float64]: ...
    @property
    def v_world_mps(self) -> npt.NDArray[np.float64]: ...
    @property
    def speed_sigma_mps(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def stationary(self) -> npt.NDArray[np.uint8]: ...
    @property
    def saturated(self) -> npt.NDArray[np.uint8]: ...
    @property
    def kicks(self) -> pd.DataFrame: ...
    @property
    def warnings(self) -> list[dict[str, Any]]: ...
    def kicks_json(self) -> str: ...
    def write(self, dir: PathLike, attitude: bool = False, signals: bool = False) -> None: ...
    def __len__(self) -> int: ...

class Calibration:
    """An accelerometer and gyroscope calibration (docs/calibration.md)."""

    @staticmethod
    def load(path: PathLike) -> "Calibration": ...
    @property
    def model(self) -> str: ...
    @property
    def warnings(self) -> list[dict[str, Any]]: ...
    def to_dict(self) -> dict[str, Any]: ...
    def write(self, path: PathLike) -> None: ...

def read(
    path: PathLike,
    *,
    format: Optional[str] = None,
    accel_range_g: Optional[float] = None,
    gyro_range_dps: Optional[float] = None,
    sample_timing: Optional[str] = None,
    sensor_delay_s: Optional[float] = None,
    rate_hz: Optional[float] = None,
    columns: Optional[str] = None,
    accel_unit: Optional[str] = None,
    gyro_unit: Optional[str] = None,
    time_unit: Optional[str] = None,
    high_g_unit: Optional[str] = None,
    high_g_range_g: Optional[float] = None,
) -> Recording: ...
def analyze(
    recording: Union[Recording, PathLike, Mapping[str, ArrayLike]],
    method: str = "smoothed",
    *,
    frame: Optional[str] = None,
    attitude: Optional[bool] = None,
    calibration: Union[None, PathLike, Calibration] = None,
    paper_gravity_window_s: Optional[float] = None,
    paper_accel_deadband_mps2: Optional[float] = None,
    paper_deadband_mode: Optional[str] = None,
    paper_reset_samples: Optional[int] = None,
    paper_velocity_threshold_mps: Optional[float] = None,
    paper_velocity_threshold_use: Optional[str] = None,
    paper_levelling: Optional[str] = None,
    smoothed_level_ground_sigma_m: Optional[float] = None,
    smoothed_contact_height_m: Optional[float] = None,
    kick_min_peak_speed_mps: Optional[float] = None,
    kick_min_backswing_height_m: Optional[float] = None,
    kick_min_backswing_m: Optional[float] = None,
    kick_min_peak_to_mean_speed: Optional[float] = None,
    kick_min_peak_over_next_motion: Optional[float] = None,
    kick_lift_over_next_motion: Optional[float] = None,
    player: Optional[str] = None,
    foot: Optional[str] = None,
    session_date: Optional[str] = None,
    **reader_options: Any,
) -> Result: ...
def simulate(
    seed: int,
    scenario: str = "paper",
    *,
    rate_hz: Optional[float] = None,
    accel_range_g: Optional[int] = None,
    gyro_range_dps: Optional[int] = None,
    impact: Optional[float] = None,
    lowpass_group_delay_s: Optional[float] = None,
    high_g_range_g: Optional[float] = None,
    ideal: Optional[bool] = None,
) -> Tuple[Recording, Result]: ...
def calibrate(
    recording: Union[Recording, PathLike],
    model: str = "full",
    gyro_model: str = "full",
    min_pose_s: float = 1.0,
    **reader_options: Any,
) -> Calibration: ...
def validate(imu: Union[Result, PathLike], side: PathLike, front: PathLike, **settings: Any) -> dict[str, Any]: ...
