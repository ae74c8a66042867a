//! Every conversion between the dimensionless problem and physical units, in one place
//! (`docs/model.md` §2, §6): a speed `Ω` (rad/s) or `n` (rev/min) maps to `γ = Ω T`, a
//! frequency `ω̄` to `ω = ω̄ / T` (rad/s) and `f = ω / 2π` (Hz).

use std::f64::consts::{PI, TAU};

/// The time scale `T` (s) of a physical beam: `γ = Ω T`, `ω̄ = ω T`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeScale(f64);

impl TimeScale {
    /// `T` in seconds (positive and finite: [`crate::problem::Scaled`] checks it).
    pub fn new(seconds: f64) -> Self {
        Self(seconds)
    }

    /// `T` (s).
    pub fn seconds(self) -> f64 {
        self.0
    }

    /// `γ = Ω T` for `Ω` in rad/s.
    pub fn speed_ratio_from_rad_s(self, angular_speed: f64) -> f64 {
        angular_speed * self.0
    }

    /// `γ = Ω T` for a speed in rev/min.
    pub fn speed_ratio_from_rpm(self, rpm: f64) -> f64 {
        rpm * PI / 30.0 * self.0
    }

    /// `Ω = γ / T` (rad/s).
    pub fn angular_speed(self, speed_ratio: f64) -> f64 {
        speed_ratio / self.0
    }

    /// `Ω` in rev/min.
    pub fn rpm(self, speed_ratio: f64) -> f64 {
        speed_ratio / self.0 * 30.0 / PI
    }

    /// `ω = ω̄ / T` (rad/s).
    pub fn rad_s(self, frequency: f64) -> f64 {
        frequency * (1.0 / self.0)
    }

    /// `f = ω̄ / (2π T)` (Hz).
    pub fn hz(self, frequency: f64) -> f64 {
        frequency * (1.0 / (self.0 * TAU))
    }

    /// `γ` in `unit`.
    pub fn speed_in(self, unit: SpeedUnit, speed_ratio: f64) -> f64 {
        match unit {
            SpeedUnit::SpeedRatio => speed_ratio,
            SpeedUnit::RadS => self.angular_speed(speed_ratio),
            SpeedUnit::Rpm => self.rpm(speed_ratio),
        }
    }

    /// `γ` from a speed given in `unit`.
    pub fn speed_ratio_from(self, unit: SpeedUnit, speed: f64) -> f64 {
        match unit {
            SpeedUnit::SpeedRatio => speed,
            SpeedUnit::RadS => self.speed_ratio_from_rad_s(speed),
            SpeedUnit::Rpm => self.speed_ratio_from_rpm(speed),
        }
    }

    /// `ω̄` in `unit`.
    pub fn frequency_in(self, unit: FrequencyUnit, frequency: f64) -> f64 {
        match unit {
            FrequencyUnit::Dimensionless => frequency,
            FrequencyUnit::RadS => self.rad_s(frequency),
            FrequencyUnit::Hz => self.hz(frequency),
        }
    }
}

/// `γ` in `unit`, for a request that may have no time scale (dimensionless requests only
/// use [`SpeedUnit::SpeedRatio`]).
pub fn speed_in(time_scale: Option<TimeScale>, unit: SpeedUnit, speed_ratio: f64) -> f64 {
    time_scale.map_or(speed_ratio, |t| t.speed_in(unit, speed_ratio))
}

/// `ω̄` in `unit`, for a request that may have no time scale.
pub fn frequency_in(time_scale: Option<TimeScale>, unit: FrequencyUnit, frequency: f64) -> f64 {
    time_scale.map_or(frequency, |t| t.frequency_in(unit, frequency))
}

/// A unit of rotation speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum SpeedUnit {
    /// `γ = ΩT` (dimensionless).
    SpeedRatio,
    /// `Ω` in rad/s.
    RadS,
    /// rev/min.
    Rpm,
}

impl SpeedUnit {
    /// The name used in requests and answers.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::SpeedRatio => "speed_ratio",
            Self::RadS => "rad_s",
            Self::Rpm => "rpm",
        }
    }

    /// An axis or column label with the unit.
    pub fn label(self) -> &'static str {
        match self {
            Self::SpeedRatio => "speed ratio γ = ΩT [-]",
            Self::RadS => "angular speed Ω [rad/s]",
            Self::Rpm => "speed [rev/min]",
        }
    }
}

/// A unit of natural frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum FrequencyUnit {
    /// `ω̄ = ωT` (dimensionless).
    Dimensionless,
    /// `f` in Hz.
    Hz,
    /// `ω` in rad/s.
    RadS,
}

impl FrequencyUnit {
    /// The name used in requests and answers.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Dimensionless => "dimensionless",
            Self::RadS => "rad_s",
            Self::Hz => "hz",
        }
    }

    /// An axis or column label with the unit.
    pub fn label(self) -> &'static str {
        match self {
            Self::Dimensionless => "natural frequency ω̄ = ωT [-]",
            Self::RadS => "natural frequency ω [rad/s]",
            Self::Hz => "natural frequency f [Hz]",
        }
    }
}

/// A speed as the request gave it: the unit and the value, echoed in the answer exactly as
/// sent (`γ` is derived from it, never the other way round).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Speed {
    /// `γ = Ω T`.
    pub speed_ratio: f64,
    /// The unit the speed was given in.
    pub unit: SpeedUnit,
    /// The value as given.
    pub given: f64,
}

impl Speed {
    /// A speed given as `γ`.
    pub fn ratio(speed_ratio: f64) -> Self {
        Self {
            speed_ratio,
            unit: SpeedUnit::SpeedRatio,
            given: speed_ratio,
        }
    }

    /// `Ω` (rad/s): the given value when it was given in rad/s.
    pub fn angular_speed(&self, t: TimeScale) -> f64 {
        match self.unit {
            SpeedUnit::RadS => self.given,
            _ => t.angular_speed(self.speed_ratio),
        }
    }

    /// rev/min: the given value when it was given in rev/min.
    pub fn rpm(&self, t: TimeScale) -> f64 {
        match self.unit {
            SpeedUnit::Rpm => self.given,
            _ => t.rpm(self.speed_ratio),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The conversions are each other's inverses and match `docs/model.md` §6 (the paper's
    /// beam: T = 0.8515 s, γ = 1 is 1.174 rad/s).
    #[test]
    fn conversions_round_trip() {
        let t = TimeScale::new(0.851_5);
        assert!((t.angular_speed(1.0) - 1.174_4).abs() < 1e-4);
        for unit in [SpeedUnit::SpeedRatio, SpeedUnit::RadS, SpeedUnit::Rpm] {
            let g = t.speed_ratio_from(unit, t.speed_in(unit, 3.7));
            assert!((g - 3.7).abs() < 1e-14, "{unit:?}");
        }
        assert!((t.rpm(t.speed_ratio_from_rpm(300.0)) - 300.0).abs() < 1e-12);
        assert!((t.hz(1.0) * TAU - t.rad_s(1.0)).abs() < 1e-15);
        assert!((t.rpm(1.0) * PI / 30.0 - t.angular_speed(1.0)).abs() < 1e-15);
        let given = Speed {
            speed_ratio: t.speed_ratio_from_rpm(300.0),
            unit: SpeedUnit::Rpm,
            given: 300.0,
        };
        assert_eq!(given.rpm(t), 300.0);
    }
}
