//! Blade files in, request bodies out (issue 26): an OpenFAST ElastoDyn blade file (with,
//! optionally, its main ElastoDyn file) or a BModes main file and section-properties file,
//! read into a `/v1/frequencies` body the user can post as is, and the list of every input the
//! model does not use (yet), with its value. No HTTP here: the handler
//! (`api/handlers/import.rs`) and the command line (`spinmodes import …`) both call these.
//!
//! - [`elastodyn`]: `BlFract`, `StrcTwst`, `BMassDen`, `FlpStff`, `EdgStff` by their column
//!   names, `AdjBlMs`, `AdjFlSt`, `AdjEdSt` applied; from the main file `TipRad`, `HubRad`,
//!   `RotSpeed`, `PreCone(1)`, `BlPitch(1)`, `TipMass(1)`.
//! - [`bmodes`]: every input (`docs/model.md` §14): `radius`, `hub_rad`, `romg` × `romg_mult`,
//!   `precone`, `bl_thp`, the tip mass with its offsets and inertia, a tower's tension wires,
//!   every multiplier applied; all thirteen columns of the section file.
//!
//! A malformed file is an [`ImportError`] with the file, the line and what was expected there.

pub mod bmodes;
pub mod elastodyn;
pub mod elastodyn_tower;
mod text;

use serde::Serialize;

/// What an import gives: the request and what it leaves out.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Imported {
    /// A `/v1/frequencies` body.
    pub request: BladeRequest,
    /// Every input read that the model does not use, with its value.
    pub not_modelled: Vec<NotModelled>,
}

/// The `/v1/frequencies` body of an imported blade: the beam, its sections with twist, the
/// speeds in rpm, both planes.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BladeRequest {
    /// Length, hub radius, pitch, precone, tip mass.
    pub beam: BladeBeam,
    /// The section table, adjustments applied.
    pub sections: Vec<BladeSection>,
    /// At rest and at the file's rotor speed (at rest alone when it gives none).
    pub rpm: Vec<f64>,
    /// `"both"`: the blade in one orientation, flap and lag together.
    pub bending: &'static str,
    /// The root's condition (`docs/model.md` §13): `"clamped"`, or `"pinned"` for BModes'
    /// pinned–free beam (`hub_conn` 4).
    pub root: &'static str,
}

/// The `beam` of an imported blade (SI units, degrees).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BladeBeam {
    /// Tip radius less hub radius (m), along the coned blade axis.
    pub length: f64,
    /// The hub radius (m).
    pub hub_radius: f64,
    /// The pitch (degrees).
    pub pitch: f64,
    /// The precone (degrees).
    pub precone: f64,
    /// A point mass at the tip (kg).
    pub tip_mass: f64,
    /// The tip mass's offsets and inertia (`docs/model.md` §14), BModes decks only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_body: Option<BladeTipBody>,
    /// A tower's tension wires as lateral springs (§14), BModes decks only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub springs: Option<Vec<BladeSpring>>,
}

/// `beam.tip_body` of an imported deck: the rotor frame of `docs/model.md` §14.
#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct BladeTipBody {
    /// m, along the lag (a tower's side-side) direction.
    pub lag_offset: f64,
    /// m, beyond the tip along the span.
    pub axial_offset: f64,
    /// m, along the flap (a tower's fore-aft) direction; ElastoDyn towers only (BModes'
    /// decks have none).
    pub flap_offset: f64,
    /// kg·m², about the span axis (twist).
    pub inertia_xx: f64,
    /// kg·m², about the lag axis (the flap or fore-aft rotation).
    pub inertia_yy: f64,
    /// kg·m², about the flap axis (the lag or side-side rotation).
    pub inertia_zz: f64,
    /// kg·m².
    pub inertia_xy: f64,
    /// kg·m².
    pub inertia_yz: f64,
    /// kg·m².
    pub inertia_zx: f64,
}

/// One spring of `beam.springs`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BladeSpring {
    /// `x/L`.
    pub station: f64,
    /// N/m in each lateral direction.
    pub stiffness: f64,
}

/// The torsion columns of an imported station (`docs/model.md` §14), BModes decks only.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TorsionColumns {
    /// `GJ`, N·m².
    pub torsion_stiffness: f64,
    /// `EA`, N.
    pub axial_stiffness: f64,
    /// kg·m.
    pub flap_inertia: f64,
    /// kg·m.
    pub edge_inertia: f64,
    /// m, from the elastic axis.
    pub cg_offset: f64,
    /// m, from the elastic axis.
    pub tension_centre_offset: f64,
}

/// One station of an imported table.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BladeSection {
    /// `x/L`.
    pub station: f64,
    /// kg/m, the mass adjustment applied.
    pub mass_per_length: f64,
    /// N·m², its adjustment applied.
    pub flap_stiffness: f64,
    /// N·m², its adjustment applied.
    pub edge_stiffness: f64,
    /// Structural twist (degrees).
    pub twist: f64,
    /// The torsion columns, where the deck gives them.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub torsion: Option<TorsionColumns>,
}

/// An input the model does not use, with its value (a number, a column or a text).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct NotModelled {
    /// Its name in the file (`GJStff`, `cg_offst`, `BldFlDmp(1)`).
    pub name: String,
    /// Its value.
    pub value: Value,
    /// Why it is left out.
    pub reason: &'static str,
}

/// A value as read.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(untagged)]
pub enum Value {
    /// A number.
    Number(f64),
    /// A column of a table, station by station.
    Column(Vec<f64>),
    /// A text (a file name, a flag).
    Text(String),
}

/// A file that cannot be read: which, where, and what was expected there.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportError {
    /// The field of the import body that held the file (`blade_file`, `main_file`,
    /// `section_properties_file`), or a field of its own (`tip_radius`).
    pub file: &'static str,
    /// 1-based line number; 0 when the error is not at a line.
    pub line: usize,
    /// What was expected.
    pub message: String,
}

impl std::fmt::Display for ImportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line > 0 {
            write!(f, "{} line {}: {}", self.file, self.line, self.message)
        } else {
            write!(f, "{}: {}", self.file, self.message)
        }
    }
}

impl std::error::Error for ImportError {}

/// The most stations a file's table may declare (`NBlInpSt`, `NTwInpSt`, BModes' `n_secs`);
/// fewer than 2 is refused too. `openapi.yaml` states it (held by the contract test).
pub const MAX_STATIONS: usize = 10_000;

/// The most blades an ElastoDyn main file's `NumBl` may give the tower import.
pub const MAX_BLADES: usize = 100;

/// Why an ElastoDyn file's pitch inertias and other columns are left out: ElastoDyn gives no
/// torsion stiffness, axial stiffness or section inertias, which the model with twist needs
/// (`docs/model.md` §14, from a BModes deck).
pub const NO_TORSION: &str = "ElastoDyn gives no torsion stiffness, axial stiffness or section \
     inertias, so its blade is bent without twist (the model with twist, docs/model.md §14, \
     takes a BModes deck's columns)";
/// Why damping and tuning inputs are left out.
pub const NOT_AN_INPUT: &str = "a simulation input of ElastoDyn (damping, modal tuning, mode shapes), not a structural property";
