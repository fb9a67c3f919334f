//! The units angles are typed and shown in.

/// The unit angles are typed and shown in (the page's angle mode); the core works in radians.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AngleUnit {
    #[default]
    Deg,
    Rad,
}

crate::json_names!(AngleUnit { "deg" => AngleUnit::Deg, "rad" => AngleUnit::Rad });

impl AngleUnit {
    /// A value in this unit, in radians.
    pub fn to_radians(self, x: f64) -> f64 {
        match self {
            AngleUnit::Deg => x.to_radians(),
            AngleUnit::Rad => x,
        }
    }

    /// A value in degrees, in this unit (exactly, in degrees).
    pub fn from_degrees(self, x: f64) -> f64 {
        match self {
            AngleUnit::Deg => x,
            AngleUnit::Rad => x.to_radians(),
        }
    }

    /// A value in radians, in this unit.
    pub fn from_radians(self, x: f64) -> f64 {
        match self {
            AngleUnit::Deg => x.to_degrees(),
            AngleUnit::Rad => x,
        }
    }

    /// The unit's symbol in LaTeX, after a number.
    pub fn latex(self) -> &'static str {
        match self {
            AngleUnit::Deg => "^\\circ",
            AngleUnit::Rad => "\\ \\text{rad}",
        }
    }

    /// The unit's symbol in text, after a number (`30°`, `0.5 rad`).
    pub fn text(self) -> &'static str {
        match self {
            AngleUnit::Deg => "°",
            AngleUnit::Rad => " rad",
        }
    }
}
