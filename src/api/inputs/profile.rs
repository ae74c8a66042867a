//! `beam.taper`, `dimensionless.taper`, `sections` and `dimensionless.sections`: non-uniform
//! beams (`docs/model.md` §10), validated into a [`Profile`] with every bad entry pointed at.

use serde::Deserialize;

use crate::api::error::ApiError;
use crate::api::inputs::{Given, positive};
use crate::api::limits::Limits;
use crate::objects_only;
use spinmodes_model::problem::Bending;
use spinmodes_model::profile::Profile;

/// A taper ratio not given: the uniform beam's.
pub const DEFAULT_TAPER_RATIO: f64 = 1.0;

/// A linear taper, tip over root (each default 1).
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct TaperInput {
    /// `r_b = b(L)/b(0)`.
    pub width_ratio: Given<f64>,
    /// `r_h = h(L)/h(0)`.
    pub thickness_ratio: Given<f64>,
}

/// One station of a blade's section table (SI units).
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct SectionInput {
    /// `x/L` from the root.
    pub station: Given<f64>,
    /// kg/m.
    pub mass_per_length: Given<f64>,
    /// Out-of-plane bending stiffness, N·m² (flapwise).
    pub flap_stiffness: Given<f64>,
    /// In-plane bending stiffness, N·m² (chordwise).
    pub edge_stiffness: Given<f64>,
    /// Structural twist at the station, degrees (`docs/model.md` §11; linear between).
    pub twist: Given<f64>,
    /// Torsion stiffness `GJ`, N·m² (`docs/model.md` §14; with the next three, the twist and
    /// stretching are solved).
    pub torsion_stiffness: Given<f64>,
    /// Axial stiffness `EA`, N (§14).
    pub axial_stiffness: Given<f64>,
    /// Mass moment of inertia per length about the chord line, kg·m (BModes' `flp_iner`, §14).
    pub flap_inertia: Given<f64>,
    /// Mass moment of inertia per length about the axis normal to the chord, kg·m (BModes'
    /// `edge_iner`, §14).
    pub edge_inertia: Given<f64>,
    /// Centre of mass's offset from the elastic axis along the chord, m (default 0, §14).
    pub cg_offset: Given<f64>,
    /// Tension centre's offset from the elastic axis along the chord, m (default 0, §14).
    pub tension_centre_offset: Given<f64>,
}

impl SectionInput {
    /// The row's §14 columns: torsion, axial, flap and edge inertia, c.g. and tension-centre
    /// offsets.
    pub fn torsion_columns(&self) -> [Option<f64>; 6] {
        [
            *self.torsion_stiffness,
            *self.axial_stiffness,
            *self.flap_inertia,
            *self.edge_inertia,
            *self.cg_offset,
            *self.tension_centre_offset,
        ]
    }
}

/// The rows of a physical table with the §14 columns (`docs/model.md` §14), or `None` when no
/// row gives any of them. Where one row gives one, every row gives the stiffnesses and
/// inertias (the offsets default to 0); each value is checked and pointed at. The stations,
/// masses and bending stiffnesses are those [`physical_table`] checks.
pub fn torsion_rows(
    sections: &[SectionInput],
) -> Result<Option<Vec<spinmodes_model::torsion::PhysicalSection>>, ApiError> {
    if !sections
        .iter()
        .any(|s| s.torsion_columns().iter().any(Option::is_some))
    {
        return Ok(None);
    }
    let mut rows = Vec::with_capacity(sections.len());
    for (i, s) in sections.iter().enumerate() {
        let at = |field: &str| format!("/sections/{i}/{field}");
        let [gj, ea, jf, je, cg, tc] = s.torsion_columns();
        let need = |field: &str, v: Option<f64>, zero_ok: bool| -> Result<f64, ApiError> {
            let v = v.ok_or_else(|| {
                ApiError::invalid(
                    at(field),
                    "is required in every row where any row gives the torsion columns \
                    (docs/model.md §14)",
                )
            })?;
            if zero_ok {
                crate::api::inputs::non_negative(&at(field), v)
            } else {
                positive(&at(field), v)
            }
        };
        let base = bending_section(i, s, "is required")?;
        rows.push(spinmodes_model::torsion::PhysicalSection {
            torsion_stiffness: need("torsion_stiffness", gj, false)?,
            axial_stiffness: need("axial_stiffness", ea, false)?,
            flap_inertia: need("flap_inertia", jf, true)?,
            edge_inertia: need("edge_inertia", je, true)?,
            cg_offset: crate::api::inputs::finite(&at("cg_offset"), cg.unwrap_or(0.0))?,
            tension_offset: crate::api::inputs::finite(
                &at("tension_centre_offset"),
                tc.unwrap_or(0.0),
            )?,
            ..base
        });
        if rows[i].flap_inertia + rows[i].edge_inertia <= 0.0 {
            return Err(ApiError::invalid(
                at("edge_inertia"),
                "flap_inertia + edge_inertia (the polar mass moment of inertia) must be \
                    positive: the twist has no inertia otherwise",
            ));
        }
    }
    Ok(Some(rows))
}

/// The rows of a physical table without the §14 columns, for the model with twist and
/// stretching held rigid ([`spinmodes_model::torsion::Fields::Bending`]: a tip body or springs
/// on an ElastoDyn tower's table): stations, twist, masses and both bending stiffnesses.
pub fn bending_rows(
    sections: &[SectionInput],
) -> Result<Vec<spinmodes_model::torsion::PhysicalSection>, ApiError> {
    sections
        .iter()
        .enumerate()
        .map(|(i, s)| {
            bending_section(
                i,
                s,
                "is required with beam.tip_body or beam.springs (both planes of a physical \
                 table, docs/model.md §14)",
            )
        })
        .collect()
}

/// Row `i`'s station, twist, mass and both bending stiffnesses as a §14 section (the other
/// columns 0), each required with `why`.
fn bending_section(
    i: usize,
    s: &SectionInput,
    why: &str,
) -> Result<spinmodes_model::torsion::PhysicalSection, ApiError> {
    let required = |field: &str, v: Option<f64>| -> Result<f64, ApiError> {
        v.ok_or_else(|| ApiError::invalid(format!("/sections/{i}/{field}"), why))
    };
    Ok(spinmodes_model::torsion::PhysicalSection {
        station: required("station", *s.station)?,
        twist: s.twist.unwrap_or(0.0),
        mass_per_length: required("mass_per_length", *s.mass_per_length)?,
        flap_stiffness: required("flap_stiffness", *s.flap_stiffness)?,
        edge_stiffness: required("edge_stiffness", *s.edge_stiffness)?,
        ..Default::default()
    })
}

/// One station of a dimensionless table (values relative to the root's).
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct RelativeSectionInput {
    /// `β = x/L`.
    pub station: Given<f64>,
    /// Mass per length (any unit: normalised by the root's).
    pub mass: Given<f64>,
    /// Bending stiffness of both planes alike (normalised by the root's).
    pub stiffness: Given<f64>,
    /// Flap bending stiffness (in place of `stiffness`; normalised by the root's).
    pub flap_stiffness: Given<f64>,
    /// Edge bending stiffness (in place of `stiffness`; relative to the root's flap
    /// stiffness, so the root's value is the edge-to-flap ratio).
    pub edge_stiffness: Given<f64>,
    /// Structural twist at the station, degrees (`docs/model.md` §11; linear between).
    pub twist: Given<f64>,
}

objects_only!(TaperInput, SectionInput, RelativeSectionInput);

impl TaperInput {
    /// The taper at `at` (`/beam/taper`, `/dimensionless/taper`).
    pub fn validate(&self, at: &str, limits: &Limits) -> Result<Profile, ApiError> {
        let most = limits.model.max_taper_ratio;
        let ratio = |field: &str, value: Option<f64>| -> Result<f64, ApiError> {
            let pointer = format!("{at}/{field}");
            let r = positive(&pointer, value.unwrap_or(DEFAULT_TAPER_RATIO))?;
            if r > most {
                return Err(ApiError::invalid(
                    pointer,
                    format!("must be at most {most} (tip over root), got {r}"),
                ));
            }
            Ok(r)
        };
        let (rb, rh) = (
            ratio("width_ratio", *self.width_ratio)?,
            ratio("thickness_ratio", *self.thickness_ratio)?,
        );
        Profile::taper(rb, rh).map_err(|e| ApiError::from_model(e, at))
    }
}

/// A table's columns after each entry's check: stations, mass, stiffness.
type Columns = (Vec<f64>, Vec<f64>, Vec<f64>);

/// Checks the station column (first 0, last 1, strictly increasing, 2 to `most`).
fn check_stations(stations: &[f64], at: &str, most: usize) -> Result<(), ApiError> {
    if !(2..=most).contains(&stations.len()) {
        return Err(ApiError::too_much_work(
            at,
            format!("needs 2 to {most} stations, got {}", stations.len()),
        ));
    }
    let last = stations.len() - 1;
    for (i, &s) in stations.iter().enumerate() {
        let pointer = format!("{at}/{i}/station");
        if i == 0 && s != 0.0 {
            return Err(ApiError::invalid(
                pointer,
                format!("the first station is the root, 0; got {s}"),
            ));
        }
        if i == last && s != 1.0 {
            return Err(ApiError::invalid(
                pointer,
                format!("the last station is the tip, 1; got {s}"),
            ));
        }
        if i > 0 && s <= stations[i - 1] {
            return Err(ApiError::invalid(
                pointer,
                format!(
                    "stations must increase strictly: {s} follows {}",
                    stations[i - 1]
                ),
            ));
        }
    }
    Ok(())
}

/// A column's range within `max_section_ratio` (largest over smallest), pointing at the row
/// of its smallest value.
fn check_ratio(values: &[f64], at: &str, column: &str, limits: &Limits) -> Result<(), ApiError> {
    let max = limits.model.max_section_ratio;
    let ratio = spinmodes_model::profile::section_ratio(values);
    if ratio <= max {
        return Ok(());
    }
    let row = |pick: fn(f64, f64) -> bool| {
        (0..values.len())
            .reduce(|a, b| if pick(values[b], values[a]) { b } else { a })
            .unwrap_or(0)
    };
    let (smallest, largest) = (row(|b, a| b < a), row(|b, a| b > a));
    Err(ApiError::invalid(
        format!("{at}/{smallest}/{column}"),
        format!(
            "the column's largest value (row {largest}, {:e}) is {ratio:e} times its smallest \
             (this row, {:e}): at most max_section_ratio = {max:e}",
            values[largest], values[smallest]
        ),
    ))
}

/// A table's length within the limit, checked before its entries are.
fn check_count(count: usize, at: &str, limits: &Limits) -> Result<(), ApiError> {
    if count > limits.model.max_sections {
        return Err(crate::over_limit!(
            at,
            limits.model.max_sections,
            "",
            "{count} stations"
        ));
    }
    Ok(())
}

/// The value at `pointer`: given, positive and finite.
fn required(pointer: String, value: Option<f64>) -> Result<f64, ApiError> {
    match value {
        Some(v) => positive(&pointer, v),
        None => Err(ApiError::invalid(pointer, "is required")),
    }
}

/// A physical table at `/sections` for the bending plane: its profile, and the root's mass per
/// length (kg/m) and stiffness (N·m²) for the time scale. Chordwise bending takes the edge
/// stiffness, flapwise the flap stiffness; only the column the plane takes is required.
pub fn physical_table(
    sections: &[SectionInput],
    bending: Bending,
    limits: &Limits,
) -> Result<(Profile, f64, f64), ApiError> {
    check_count(sections.len(), "/sections", limits)?;
    let column = match bending {
        Bending::Chordwise => "edge_stiffness",
        Bending::Flapwise | Bending::FlapLag => "flap_stiffness",
    };
    let mut columns: Columns = Default::default();
    for (i, s) in sections.iter().enumerate() {
        let at = |field: &str| format!("/sections/{i}/{field}");
        let station = s
            .station
            .ok_or_else(|| ApiError::invalid(at("station"), "is required"))?;
        if !station.is_finite() {
            return Err(ApiError::invalid(at("station"), "must be finite"));
        }
        columns.0.push(station);
        columns
            .1
            .push(required(at("mass_per_length"), *s.mass_per_length)?);
        let stiffness = match bending {
            Bending::Chordwise => s.edge_stiffness,
            Bending::Flapwise | Bending::FlapLag => s.flap_stiffness,
        };
        columns.2.push(required(at(column), *stiffness)?);
    }
    check_stations(&columns.0, "/sections", limits.model.max_sections)?;
    check_ratio(&columns.1, "/sections", "mass_per_length", limits)?;
    check_ratio(&columns.2, "/sections", column, limits)?;
    let (m0, e0) = (columns.1[0], columns.2[0]);
    let profile = Profile::table(columns.0, columns.1, columns.2)
        .map_err(|e| ApiError::from_model(e, "/sections"))?;
    Ok((profile, m0, e0))
}

/// The planes a physical table gives: flap and edge stiffness in every row, or only one of them.
pub fn table_planes(sections: &[SectionInput]) -> (bool, bool) {
    (
        sections.iter().all(|s| s.flap_stiffness.is_some()),
        sections.iter().all(|s| s.edge_stiffness.is_some()),
    )
}

/// A table's stations beside one of its columns.
type StationColumn = (Vec<f64>, Vec<f64>);

/// The stations and twist column of a table (`twist` per row, degrees), each twist within
/// `max_angle_degrees`: `None` when no row gives one, an error naming the first row without one
/// when only some do. `read` gives a row's station and twist (the stations are checked with the
/// table's other columns).
pub fn twist_column<T>(
    rows: &[T],
    read: impl Fn(&T) -> (Option<f64>, Option<f64>),
    at: &str,
    limits: &Limits,
) -> Result<Option<StationColumn>, ApiError> {
    if rows.iter().all(|r| read(r).1.is_none()) {
        return Ok(None);
    }
    let mut columns = (
        Vec::with_capacity(rows.len()),
        Vec::with_capacity(rows.len()),
    );
    for (i, r) in rows.iter().enumerate() {
        let (station, twist) = read(r);
        let pointer = format!("{at}/{i}/twist");
        let twist = match twist {
            Some(t) => crate::api::inputs::orientation::angle(&pointer, Some(t), limits)?,
            None => {
                return Err(ApiError::invalid(
                    pointer,
                    "is required in every row once one row gives it (0 for none)",
                ));
            }
        };
        columns.0.push(station.unwrap_or(0.0));
        columns.1.push(twist);
    }
    Ok(Some(columns))
}

/// A dimensionless table at `/dimensionless/sections` for the bending plane: its profile
/// and the root value of the stiffness column it took. Rows give `stiffness` (both planes
/// alike, root value 1 after normalising) or `flap_stiffness` and `edge_stiffness` (the
/// flapwise and chordwise planes; the edge column is relative to the root's flap value, so
/// its root value over the flap's is the edge-to-flap ratio).
pub fn relative_table(
    sections: &[RelativeSectionInput],
    bending: Bending,
    limits: &Limits,
) -> Result<(Profile, f64), ApiError> {
    let at = "/dimensionless/sections";
    check_count(sections.len(), at, limits)?;
    let split = sections
        .iter()
        .any(|s| s.flap_stiffness.is_some() || s.edge_stiffness.is_some());
    let column = match (split, bending) {
        (false, _) => "stiffness",
        (true, Bending::Chordwise) => "edge_stiffness",
        (true, _) => "flap_stiffness",
    };
    let mut columns: Columns = Default::default();
    let mut flap_root = None;
    for (i, s) in sections.iter().enumerate() {
        let field = |name: &str| format!("{at}/{i}/{name}");
        let station = s
            .station
            .ok_or_else(|| ApiError::invalid(field("station"), "is required"))?;
        if !station.is_finite() {
            return Err(ApiError::invalid(field("station"), "must be finite"));
        }
        if split && s.stiffness.is_some() {
            return Err(ApiError::invalid(
                field("stiffness"),
                "give stiffness (both planes alike) or flap_stiffness and edge_stiffness, \
                    not both kinds in one table",
            ));
        }
        columns.0.push(station);
        columns.1.push(required(field("mass"), *s.mass)?);
        let value = match column {
            "stiffness" => s.stiffness,
            "edge_stiffness" => s.edge_stiffness,
            _ => s.flap_stiffness,
        };
        columns.2.push(required(field(column), *value)?);
        if i == 0 && split {
            flap_root = Some(required(field("flap_stiffness"), *s.flap_stiffness)?);
        }
    }
    check_stations(&columns.0, at, limits.model.max_sections)?;
    check_ratio(&columns.1, at, "mass", limits)?;
    check_ratio(&columns.2, at, column, limits)?;
    let root = columns.2[0] / flap_root.unwrap_or(columns.2[0]);
    let profile =
        Profile::table(columns.0, columns.1, columns.2).map_err(|e| ApiError::from_model(e, at))?;
    Ok((profile, root))
}
