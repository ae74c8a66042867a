//! An OpenFAST ElastoDyn tower file, with the main ElastoDyn file and the blade file, into a
//! `/v1/mode-shapes` body: the tower as a cantilever at rest with the rotor–nacelle assembly
//! (RNA) on its top as one rigid body (`beam.tip_body`, `docs/model.md` §14, the twist and the
//! stretching held rigid as ElastoDyn's tower has neither), fore-aft as `flap` and side-side as
//! `lag`, so that `flap k` and `lag k` are the modes of ElastoDyn's `TwFAMkSh` and `TwSSMkSh`.
//!
//! The RNA is what the main file and the blade file give, nothing added:
//! - the nacelle: `NacMass` at (`NacCMxn`, `NacCMyn`, `NacCMzn`), and `NacYIner` about the yaw
//!   axis (ElastoDyn's own: less `NacMass` times the squared horizontal offset about the
//!   nacelle's centre of mass; no other inertia, as ElastoDyn has none);
//! - the yaw bearing: `YawBrMass` at the tower top;
//! - the hub: `HubMass` at `HubCM` along the shaft from the apex;
//! - the blades: `NumBl` line masses (`BMassDen` × `AdjBlMs` from `HubRad` to `TipRad` along
//!   each blade's coned axis, `PreCone(k)`, evenly spaced in azimuth from blade 1 up) and their
//!   `TipMass(k)`; the apex at `Twr2Shft` above the top and `OverHang` along the shaft, tilted
//!   by `ShftTilt`.
//!
//! The hub is a point mass and the blades are their mass at their centre, neither with rotary
//! inertia: the hub and the drivetrain turn freely about the shaft (ElastoDyn's drivetrain and
//! generator degrees of freedom), so `HubIner` and `GenIner` do not follow the tower top and
//! are listed as not modelled, and the blades are flexible bodies of their own whose lowest
//! modes lie between the tower's first and second, so their spread does not turn with the top
//! either (taken as a rigid rotor, the NREL 5-MW tower's second fore-aft mode falls from 2.80
//! to 2.25 Hz).
//! The tower-top frame of ElastoDyn (`x` downwind, `y` lateral, `z` up) maps to §14's by
//! `x ← z`, `y ← −y`, `z ← x` (a rotation).

use crate::import::elastodyn::{ElastoDynFiles, distributed};
use crate::import::text::Lines;
use crate::import::{
    BladeBeam, BladeRequest, BladeTipBody, ImportError, Imported, NotModelled, Value,
};

/// What `POST /v1/import/elastodyn-tower` takes.
#[derive(Debug, Clone, Copy)]
pub struct TowerFiles<'a> {
    /// The tower file's text.
    pub tower_file: &'a str,
    /// The main ElastoDyn file's text (the tower's height and the RNA).
    pub main_file: &'a str,
    /// The blade file's text (the blades' mass).
    pub blade_file: &'a str,
}

/// The tower file's columns the model reads, by their ElastoDyn names.
const USED: [&str; 4] = ["HtFract", "TMassDen", "TwFAStif", "TwSSStif"];

/// The tower file's adjustment factors of those columns.
const ADJUSTMENTS: [&str; 3] = ["AdjTwMa", "AdjFASt", "AdjSSSt"];

/// Why the tower file's own mode shapes are left out.
pub const RECOMPUTED: &str = "the tower's mode shape this import's request recomputes: post it \
     to /v1/mode-shapes with polynomials true (flap k is TwFAMkSh, lag k is TwSSMkSh)";

/// Why the rotor's inertia about the shaft is left out.
const FREE_ROTOR: &str = "about the shaft axis, about which the rotor turns freely (ElastoDyn's \
     drivetrain and generator degrees of freedom): it does not follow the tower top, and the \
     hub is a point mass";

/// The main file's structural inputs the model does not use, and why.
const MAIN_NOT_MODELLED: [(&str, &str); 7] = [
    ("HubIner", FREE_ROTOR),
    ("GenIner", FREE_ROTOR),
    (
        "TwrNodes",
        "ElastoDyn's own tower mesh; spinmodes' methods choose the mesh",
    ),
    ("PtfmMass", "the platform: the tower is clamped at its base"),
    (
        "PtfmRIner",
        "the platform: the tower is clamped at its base",
    ),
    (
        "PtfmPIner",
        "the platform: the tower is clamped at its base",
    ),
    (
        "PtfmYIner",
        "the platform: the tower is clamped at its base",
    ),
];

/// One rigid piece of the RNA in ElastoDyn's tower-top frame: mass, centre of mass, inertia
/// tensor about it.
#[derive(Debug, Clone, Copy)]
struct Piece {
    mass: f64,
    at: [f64; 3],
    inertia: [[f64; 3]; 3],
}

impl Piece {
    fn point(mass: f64, at: [f64; 3]) -> Self {
        Self {
            mass,
            at,
            inertia: [[0.0; 3]; 3],
        }
    }

    /// The pieces as one: the total mass, its centre and the tensor about it (parallel axes).
    fn sum(pieces: &[Piece]) -> Piece {
        let mass: f64 = pieces.iter().map(|p| p.mass).sum();
        let mut at = [0.0; 3];
        if mass > 0.0 {
            for (k, c) in at.iter_mut().enumerate() {
                *c = pieces.iter().map(|p| p.mass * p.at[k]).sum::<f64>() / mass;
            }
        }
        let mut inertia = [[0.0; 3]; 3];
        for p in pieces {
            let d = [p.at[0] - at[0], p.at[1] - at[1], p.at[2] - at[2]];
            let d2 = d.iter().map(|x| x * x).sum::<f64>();
            for i in 0..3 {
                for j in 0..3 {
                    let delta = if i == j { d2 } else { 0.0 };
                    inertia[i][j] += p.inertia[i][j] + p.mass * (delta - d[i] * d[j]);
                }
            }
        }
        Piece { mass, at, inertia }
    }
}

/// Reads the files into a request and the inputs it leaves out.
pub fn import(files: TowerFiles<'_>) -> Result<Imported, ImportError> {
    let tower = Lines::new("tower_file", files.tower_file);
    let table = distributed(
        &tower,
        files.tower_file,
        ["NTwInpSt", "DISTRIBUTED TOWER PROPERTIES"],
        ADJUSTMENTS,
        USED,
        |_| {
            "ElastoDyn's tower has no torsion, stretching or section inertia: the tower is \
             bent in both planes with its twist and stretching rigid"
        },
    )?;
    let sections = table.sections([0, 1, 2, 3], None);
    let shapes = ["TwFAM1Sh", "TwFAM2Sh", "TwSSM1Sh", "TwSSM2Sh"];
    let mut not_modelled = table.not_modelled;
    for n in &mut not_modelled {
        if shapes
            .iter()
            .any(|s| n.name.get(..8).is_some_and(|p| p.eq_ignore_ascii_case(s)))
        {
            n.reason = RECOMPUTED;
        }
    }
    let (length, body) = top(files, &mut not_modelled)?;
    Ok(Imported {
        request: BladeRequest {
            beam: BladeBeam {
                length,
                hub_radius: 0.0,
                pitch: 0.0,
                precone: 0.0,
                tip_mass: body.0,
                tip_body: Some(body.1),
                springs: None,
            },
            sections,
            rpm: vec![0.0],
            bending: "both",
            root: spinmodes_model::problem::Root::Clamped.as_str(),
        },
        not_modelled,
    })
}

/// The tower's flexible height and its top's rigid body (mass, §14's `tip_body`).
fn top(
    files: TowerFiles<'_>,
    not_modelled: &mut Vec<NotModelled>,
) -> Result<(f64, (f64, BladeTipBody)), ImportError> {
    let main = Lines::new("main_file", files.main_file);
    let get = |name: &str| -> Result<f64, ImportError> { Ok(main.number(&[name])?.1) };
    let or_zero = |name: &str| -> Result<f64, ImportError> {
        Ok(main.optional(&[name])?.map_or(0.0, |(_, v)| v))
    };
    let at = |name: &str| main.find(&[name]).map_or(0, |(line, _)| line);
    // A mass, not negative.
    let mass = |name: &str, value: f64| -> Result<f64, ImportError> {
        if value >= 0.0 {
            Ok(value)
        } else {
            Err(main.error(
                at(name),
                format!("{name} must not be negative; got {value} kg"),
            ))
        }
    };
    // OpenFAST's TowerBsHt, or FAST 7's rigid base TwrRBHt above the draft TwrDraft.
    let height = match main.optional(&["TowerBsHt"])? {
        Some((_, base)) => get("TowerHt")? - base,
        None => get("TowerHt")? + or_zero("TwrDraft")? - or_zero("TwrRBHt")?,
    };
    if !(height.is_finite() && height > 0.0) {
        return Err(main.error(
            0,
            format!("the tower's flexible height (TowerHt less its base) must be positive; got {height} m"),
        ));
    }
    for (name, reason) in MAIN_NOT_MODELLED {
        if let Some((_, v)) = main.optional(&[name])? {
            not_modelled.push(NotModelled {
                name: name.to_string(),
                value: Value::Number(v),
                reason,
            });
        }
    }
    let tilt = get("ShftTilt")?.to_radians();
    let shaft = [tilt.cos(), 0.0, tilt.sin()];
    let up = [-tilt.sin(), 0.0, tilt.cos()];
    let apex_along = get("OverHang")?;
    let twr2shft = get("Twr2Shft")?;
    let apex = [apex_along * shaft[0], 0.0, twr2shft + apex_along * shaft[2]];
    let along =
        |p: [f64; 3], s: f64, d: [f64; 3]| [p[0] + s * d[0], p[1] + s * d[1], p[2] + s * d[2]];
    let nac_mass = mass("NacMass", get("NacMass")?)?;
    let nac = [get("NacCMxn")?, get("NacCMyn")?, get("NacCMzn")?];
    let yaw_about_cm = get("NacYIner")? - nac_mass * (nac[0] * nac[0] + nac[1] * nac[1]);
    if yaw_about_cm < 0.0 {
        return Err(main.error(
            at("NacYIner"),
            format!(
                "NacYIner ({} kg·m²) is about the yaw axis and must be at least NacMass × \
                 (NacCMxn² + NacCMyn²) ({} kg·m²), as ElastoDyn requires",
                get("NacYIner")?,
                nac_mass * (nac[0] * nac[0] + nac[1] * nac[1])
            ),
        ));
    }
    let mut nacelle = Piece::point(nac_mass, nac);
    nacelle.inertia[2][2] = yaw_about_cm;
    // The rotor: the hub and the blades.
    let blade = crate::import::elastodyn::import(ElastoDynFiles {
        blade_file: files.blade_file,
        main_file: Some(files.main_file),
        tip_radius: None,
        hub_radius: None,
    })?;
    let (hub_radius, length) = (blade.request.beam.hub_radius, blade.request.beam.length);
    let blades = get("NumBl")?;
    if !(blades >= 1.0 && blades.fract() == 0.0 && blades <= crate::import::MAX_BLADES as f64) {
        return Err(main.error(
            at("NumBl"),
            format!(
                "NumBl must be a whole number of blades from 1 to {}; got {blades}",
                crate::import::MAX_BLADES
            ),
        ));
    }
    let blades = blades as usize;
    let hub = Piece::point(
        mass("HubMass", get("HubMass")?)?,
        along(apex, or_zero("HubCM")?, shaft),
    );
    // One blade's mass and first moment about the apex along its axis: three-point Gauss on
    // each interval, exact for the linear mass.
    let gauss = [
        (-(0.6f64).sqrt(), 5.0 / 9.0),
        (0.0, 8.0 / 9.0),
        ((0.6f64).sqrt(), 5.0 / 9.0),
    ];
    let (mut line_mass, mut line_moment) = (0.0, 0.0);
    for w in blade.request.sections.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let span = (b.station - a.station) * length;
        for (x, g) in gauss {
            let t = 0.5 * (1.0 + x);
            let m =
                0.5 * g * span * (a.mass_per_length + t * (b.mass_per_length - a.mass_per_length));
            line_mass += m;
            line_moment += m * (hub_radius + (a.station + t * (b.station - a.station)) * length);
        }
    }
    // The blades as their mass at their centre (flexible bodies of their own in ElastoDyn,
    // their lowest modes between the tower's first and second), the hub as a point (it turns
    // freely about the shaft): neither's rotary inertia follows the top.
    let mut blade_pieces = Vec::with_capacity(blades);
    for k in 0..blades {
        let psi = 2.0 * std::f64::consts::PI * k as f64 / blades as f64;
        let cone = or_zero(&format!("PreCone({})", k + 1))?.to_radians();
        let radial = [psi.cos() * up[0], psi.sin(), psi.cos() * up[2]];
        let axis = [
            cone.cos() * radial[0] + cone.sin() * shaft[0],
            cone.cos() * radial[1] + cone.sin() * shaft[1],
            cone.cos() * radial[2] + cone.sin() * shaft[2],
        ];
        let name = format!("TipMass({})", k + 1);
        let tip_mass = mass(&name, or_zero(&name)?)?;
        let total = line_mass + tip_mass;
        let centre = if total > 0.0 {
            (line_moment + tip_mass * (hub_radius + length)) / total
        } else {
            0.0
        };
        blade_pieces.push(Piece::point(total, along(apex, centre, axis)));
    }
    let all_blades = Piece::sum(&blade_pieces);
    let pieces = [
        nacelle,
        Piece::point(mass("YawBrMass", or_zero("YawBrMass")?)?, [0.0; 3]),
        hub,
        Piece::point(all_blades.mass, all_blades.at),
    ];
    let rna = Piece::sum(&pieces);
    let j = rna.inertia;
    Ok((
        height,
        (
            rna.mass,
            BladeTipBody {
                lag_offset: -rna.at[1],
                axial_offset: rna.at[2],
                flap_offset: rna.at[0],
                inertia_xx: j[2][2],
                inertia_yy: j[1][1],
                inertia_zz: j[0][0],
                inertia_xy: -j[2][1],
                inertia_yz: -j[1][0],
                inertia_zx: j[0][2],
            },
        ),
    ))
}
