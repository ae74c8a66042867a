//! OpenFAST ElastoDyn blade files (and the main ElastoDyn file's rotor inputs) into a
//! `/v1/frequencies` body. The distributed properties are read by their column names, so the
//! OpenFAST five-column table and FAST 7's seventeen-column one both read; every other input
//! of the blade file, and the main file's blade-1 inputs that the model does not use, are
//! listed in `not_modelled`.

use crate::import::text::{Lines, parse};
use crate::import::{
    BladeBeam, BladeRequest, BladeSection, ImportError, Imported, MAX_STATIONS, NO_TORSION,
    NOT_AN_INPUT, NotModelled, Value,
};

/// What `POST /v1/import/elastodyn` takes.
#[derive(Debug, Clone, Copy)]
pub struct ElastoDynFiles<'a> {
    /// The blade file's text.
    pub blade_file: &'a str,
    /// The main ElastoDyn file's text (rotor speed, precone, pitch, radii, tip mass).
    pub main_file: Option<&'a str>,
    /// `TipRad` (m), when the main file does not give it (or to override it).
    pub tip_radius: Option<f64>,
    /// `HubRad` (m), likewise.
    pub hub_radius: Option<f64>,
}

/// The columns the model reads, by their ElastoDyn names.
const USED: [&str; 5] = ["BlFract", "StrcTwst", "BMassDen", "FlpStff", "EdgStff"];

/// The blade file's adjustment factors that scale the columns the model reads.
const ADJUSTMENTS: [&str; 3] = ["AdjBlMs", "AdjFlSt", "AdjEdSt"];

/// The main file's inputs the request takes.
const ROTOR: [&str; 6] = [
    "TipRad",
    "HubRad",
    "RotSpeed",
    "PreCone(1)",
    "BlPitch(1)",
    "TipMass(1)",
];

/// The main file's blade-1 inputs the model does not use.
const MAIN_NOT_MODELLED: [(&str, &str); 3] = [
    (
        "BldNodes",
        "ElastoDyn's own blade mesh; spinmodes' methods choose the mesh",
    ),
    ("PBrIner(1)", NO_TORSION),
    ("BlPIner(1)", NO_TORSION),
];

/// Reads the files into a request and the inputs it leaves out.
pub fn import(files: ElastoDynFiles<'_>) -> Result<Imported, ImportError> {
    let blade = Lines::new("blade_file", files.blade_file);
    let table = distributed(
        &blade,
        files.blade_file,
        ["NBlInpSt", "DISTRIBUTED BLADE PROPERTIES"],
        ADJUSTMENTS,
        USED,
        column_reason,
    )?;
    let sections = table.sections([0, 2, 3, 4], Some(1));
    let mut not_modelled = table.not_modelled;
    let (beam, rpm) = rotor(files, &mut not_modelled)?;
    Ok(Imported {
        request: BladeRequest {
            beam,
            sections,
            rpm,
            bending: "both",
            root: spinmodes_model::problem::Root::Clamped.as_str(),
        },
        not_modelled,
    })
}

/// An ElastoDyn file's table of distributed properties, read by its column names.
pub(crate) struct Distributed<const N: usize> {
    /// The adjustment factors, as named.
    pub factors: [f64; 3],
    /// Where each used column is in a row.
    pub used: [usize; N],
    /// The rows, each at least as long as the header.
    pub rows: Vec<Vec<f64>>,
    /// The other columns, and every other `value  Name` line of the file.
    pub not_modelled: Vec<NotModelled>,
}

impl<const N: usize> Distributed<N> {
    /// The table's sections: the used columns `[station, mass, flap, edge]` (indices into
    /// `used`), the three adjustment factors applied in that order, the twist from `twist`.
    pub fn sections(&self, [x, m, f, e]: [usize; 4], twist: Option<usize>) -> Vec<BladeSection> {
        let column = |k: usize| self.used[k];
        self.rows
            .iter()
            .map(|r| BladeSection {
                torsion: None,
                station: r[column(x)],
                twist: twist.map_or(0.0, |t| r[column(t)]),
                mass_per_length: r[column(m)] * self.factors[0],
                flap_stiffness: r[column(f)] * self.factors[1],
                edge_stiffness: r[column(e)] * self.factors[2],
            })
            .collect()
    }
}

/// Reads the table of `text` (read as `file`) after the line containing `section`:
/// `count_name` stations (a whole number from 2 to 10,000), the `adjustments` factors, the
/// header naming every column of `used_names` (case-insensitive), the units line, the rows;
/// every other column is left out with `reason(name)`, every other input line as not an input.
pub(crate) fn distributed<const N: usize>(
    file: &Lines<'_>,
    text: &str,
    [count_name, section]: [&str; 2],
    adjustments: [&str; 3],
    used_names: [&str; N],
    reason: fn(&str) -> &'static str,
) -> Result<Distributed<N>, ImportError> {
    let (count_line, count) = file.number(&[count_name])?;
    if !(count >= 2.0 && count.fract() == 0.0 && count <= MAX_STATIONS as f64) {
        return Err(file.error(
            count_line,
            format!(
                "{count_name} must be a whole number of stations from 2 to {MAX_STATIONS}; got \
                 {count}"
            ),
        ));
    }
    let count = count as usize;
    let mut factors = [1.0; 3];
    for (f, name) in factors.iter_mut().zip(adjustments) {
        *f = file.number(&[name])?.1;
    }
    let title = file
        .position(section)
        .ok_or_else(|| file.error(0, format!("no {section} section")))?;
    let header = file.line(
        title + 1,
        &format!("the column names ({})", used_names.join(" ")),
    )?;
    let names: Vec<String> = header.split_whitespace().map(str::to_string).collect();
    let mut used = [0; N];
    for (slot, name) in used.iter_mut().zip(used_names) {
        *slot = names
            .iter()
            .position(|n| n.eq_ignore_ascii_case(name))
            .ok_or_else(|| {
                file.error(
                    title + 1,
                    format!(
                        "expected the column names, {name} among them; found {:?}",
                        header.trim()
                    ),
                )
            })?;
    }
    let rows = file.rows(title + 3, count, &names)?;
    let mut not_modelled: Vec<NotModelled> = names
        .iter()
        .enumerate()
        .filter(|(k, _)| !used.contains(k))
        .map(|(k, name)| NotModelled {
            name: name.clone(),
            value: Value::Column(rows.iter().map(|r| r[k]).collect()),
            reason: reason(name),
        })
        .collect();
    let taken: Vec<&str> = [count_name].into_iter().chain(adjustments).collect();
    not_modelled.extend(other_inputs(text, &taken, &(title..title + 3 + count)));
    Ok(Distributed {
        factors,
        used,
        rows,
        not_modelled,
    })
}

/// Why a distributed-property column other than the five is left out.
fn column_reason(name: &str) -> &'static str {
    match name.to_ascii_lowercase().as_str() {
        "pitchaxis" | "aerocent" | "aerorefx" | "aeroorig" => {
            "an aerodynamic reference, not a structural property"
        }
        "precrvref" | "preswpref" => "blade pre-curve and pre-sweep are not modelled",
        _ => NO_TORSION,
    }
}

/// The `value  Name` lines of `text` outside `skip` (1-based lines) and not in `taken`, as
/// not-modelled inputs.
pub(crate) fn other_inputs(
    text: &str,
    taken: &[&str],
    skip: &std::ops::Range<usize>,
) -> Vec<NotModelled> {
    text.lines()
        .enumerate()
        .filter(|(i, _)| !skip.contains(&(i + 1)) && *i > 1)
        .filter_map(|(_, line)| {
            let mut words = line.split_whitespace();
            let (first, name) = (words.next()?, words.next()?);
            let starts = name.chars().next()?;
            if !starts.is_ascii_alphabetic() || first.starts_with('-') && parse(first).is_none() {
                return None;
            }
            if taken.iter().any(|t| t.eq_ignore_ascii_case(name)) {
                return None;
            }
            let value = match parse(first) {
                Some(v) => Value::Number(v),
                None if first.eq_ignore_ascii_case("true")
                    || first.eq_ignore_ascii_case("false") =>
                {
                    Value::Text(first.to_string())
                }
                None => return None,
            };
            Some(NotModelled {
                name: name.to_string(),
                value,
                reason: NOT_AN_INPUT,
            })
        })
        .collect()
}

/// The beam and the speeds: the radii from the body or the main file, rpm, precone, pitch and
/// tip mass from the main file (none without it).
fn rotor(
    files: ElastoDynFiles<'_>,
    not_modelled: &mut Vec<NotModelled>,
) -> Result<(BladeBeam, Vec<f64>), ImportError> {
    let mut read = [None; 6];
    if let Some(text) = files.main_file {
        let main = Lines::new("main_file", text);
        for (slot, name) in read.iter_mut().zip(ROTOR) {
            *slot = main.optional(&[name])?.map(|(_, v)| v);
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
    }
    let [tip, hub, rpm, precone, pitch, tip_mass] = read;
    let missing = |field: &'static str, name: &str| ImportError {
        file: field,
        line: 0,
        message: format!("is required: give it, or a main_file with {name}"),
    };
    let tip = files
        .tip_radius
        .or(tip)
        .ok_or_else(|| missing("tip_radius", "TipRad"))?;
    let hub = files
        .hub_radius
        .or(hub)
        .ok_or_else(|| missing("hub_radius", "HubRad"))?;
    if !(tip.is_finite() && hub.is_finite() && hub >= 0.0 && tip > hub) {
        return Err(ImportError {
            file: "tip_radius",
            line: 0,
            message: format!("must exceed the hub radius: tip {tip} m, hub {hub} m"),
        });
    }
    let rpm = match rpm {
        Some(r) if r != 0.0 => vec![0.0, r],
        _ => vec![0.0],
    };
    Ok((
        BladeBeam {
            length: tip - hub,
            hub_radius: hub,
            pitch: pitch.unwrap_or(0.0),
            precone: precone.unwrap_or(0.0),
            tip_mass: tip_mass.unwrap_or(0.0),
            tip_body: None,
            springs: None,
        },
        rpm,
    ))
}
