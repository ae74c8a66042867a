//! BModes main (`.bmi`) and section-properties files into a `/v1/frequencies` body. The main
//! file's inputs are found by the names its lines carry (BModes' own and pyBmodes' spellings),
//! the section table's columns by their header names; every multiplier is applied. Every
//! input goes into the request (`docs/model.md` §14: the torsion, axial and inertia columns,
//! the offsets, the tip mass's offsets and inertia, a tower's tension wires as springs), read
//! as §14 says BModes' equations read it: the tension centre from the shear centre
//! (`tc_offst − sc_offst`), the c.g. from the reference axis, a tower's section with its edge
//! columns its flap ones and no twist or offsets. What is listed as not modelled: BModes' own
//! mesh, an inertia twist other than the structural one, and, with a precone, the torsion
//! columns (§14 has no precone: the blade is then bent with it, without its twist).

use crate::import::text::Lines;
use crate::import::{
    BladeBeam, BladeRequest, BladeSection, BladeSpring, BladeTipBody, ImportError, Imported,
    NotModelled, TorsionColumns, Value,
};

/// What `POST /v1/import/bmodes` takes.
#[derive(Debug, Clone, Copy)]
pub struct BModesFiles<'a> {
    /// The `.bmi` main file's text.
    pub main_file: &'a str,
    /// The section-properties file's text.
    pub section_properties_file: &'a str,
}

/// The section columns, in the order they are read: every one of BModes' (`tw_iner` is
/// compared with `str_tw`).
const COLUMNS: [&str; 13] = [
    "sec_loc",
    "str_tw",
    "tw_iner",
    "mass_den",
    "flp_iner",
    "edge_iner",
    "flp_stff",
    "edge_stff",
    "tor_stff",
    "axial_stff",
    "cg_offst",
    "sc_offst",
    "tc_offst",
];

/// The multipliers of the columns from `mass_den` on, in [`COLUMNS`]' order.
const MULTIPLIERS: [&str; 10] = [
    "sec_mass_mult",
    "flp_iner_mult",
    "lag_iner_mult",
    "flp_stff_mult",
    "edge_stff_mult",
    "tor_stff_mult",
    "axial_stff_mult",
    "cg_offst_mult",
    "sc_offst_mult",
    "tc_offst_mult",
];

/// Why the torsion columns are left out of a coned blade.
const PRECONE: &str = "precone with twist is not modelled (docs/model.md §14; pyBmodes drops the \
     precone instead): the blade is bent with its precone, without twist, stretching or offsets";

/// Reads the files into a request and the inputs it leaves out.
pub fn import(files: BModesFiles<'_>) -> Result<Imported, ImportError> {
    let main = Lines::new("main_file", files.main_file);
    // beam_type 1: a blade; 2: a tower, at rest (BModes sets its speed, precone and pitch to
    // zero), its fore-aft plane the flap columns and its side-side plane the edge columns.
    let (line, beam_type) = main.number(&["beam_type"])?;
    let tower = match beam_type {
        1.0 => false,
        2.0 => true,
        _ => {
            return Err(main.error(
                line,
                format!("beam_type {beam_type}: 1 (a blade) or 2 (a tower)"),
            ));
        }
    };
    if tower
        && let Some((line, support)) = main.optional(&["tow_support"])?
        && support != 0.0
        && support != 1.0
    {
        return Err(main.error(
            line,
            format!(
                "tow_support {support}: a free-standing tower (0) and tension wires (1) are \
                 modelled; platforms and monopiles (2) are not"
            ),
        ));
    }
    // hub_conn: 1 cantilevered, 2 free–free, 3 axial and torsion held only, 4 pinned–free
    // (pyBModes' numbering, which BModes 3.00's files use).
    let (line, hub_conn) = main.number(&["hub_conn"])?;
    let root = match hub_conn {
        1.0 => spinmodes_model::problem::Root::Clamped,
        4.0 => spinmodes_model::problem::Root::Pinned,
        _ => {
            return Err(main.error(
                line,
                format!(
                    "hub_conn {hub_conn}: the cantilevered (1) and pinned-free (4) roots are \
                     modelled; free-free (2) and axial-and-torsion-only (3) are not"
                ),
            ));
        }
    };
    if let Some((line, id_mat)) = main.optional(&["id_mat"])?
        && id_mat != 1.0
    {
        return Err(main.error(
            line,
            format!("id_mat {id_mat}: only isotropic sections (1) are read"),
        ));
    }
    let rpm = if tower {
        0.0
    } else {
        main.number(&["romg", "rot_rpm"])?.1
            * main
                .optional(&["romg_mult", "rpm_mult"])?
                .map_or(1.0, |(_, v)| v)
    };
    let angle = |name: &str| -> Result<f64, ImportError> {
        Ok(match tower {
            true => 0.0,
            false => main.optional(&[name])?.map_or(0.0, |(_, v)| v),
        })
    };
    let radius = main.number(&["radius"])?.1;
    let (hub_line, hub) = main.number(&["hub_rad"])?;
    if !(hub >= 0.0 && radius > hub) {
        return Err(main.error(
            hub_line,
            format!("the tip radius ({radius} m) must exceed the hub radius ({hub} m)"),
        ));
    }
    let multiplier = |name: &str| -> Result<f64, ImportError> {
        Ok(main.optional(&[name])?.map_or(1.0, |(_, v)| v))
    };
    let multipliers = MULTIPLIERS
        .iter()
        .map(|m| multiplier(m))
        .collect::<Result<Vec<f64>, _>>()?;
    let precone = angle("precone")?;
    let mut not_modelled = Vec::new();
    if let Some((_, n)) = main.optional(&["nselt"])? {
        not_modelled.push(NotModelled {
            name: "nselt".to_string(),
            value: Value::Number(n),
            reason: "BModes' own mesh; spinmodes' methods choose the mesh (its printed values are mesh-limited)",
        });
    }
    let tip_mass = main.optional(&["tip_mass"])?.map_or(0.0, |(_, v)| v);
    let tip = |name: &str| -> Result<f64, ImportError> {
        Ok(main.optional(&[name])?.map_or(0.0, |(_, v)| v))
    };
    let (ixx, iyy, izz, ixy, izx, iyz) = (
        tip("ixx_tip")?,
        tip("iyy_tip")?,
        tip("izz_tip")?,
        tip("ixy_tip")?,
        tip("izx_tip")?,
        tip("iyz_tip")?,
    );
    // BModes' tip axes to §14's (x span, y lag or side-side, z flap or fore-aft), as pyBmodes
    // remaps them; the c.m. offsets as a rigid body has them (§14, "Where BModes differs").
    let tip_body = if tower {
        BladeTipBody {
            lag_offset: 0.0 - tip("cm_loc")?,
            axial_offset: tip("cm_axial")?,
            flap_offset: 0.0,
            inertia_xx: izz,
            inertia_yy: ixx,
            inertia_zz: iyy,
            inertia_xy: 0.0 - izx,
            inertia_yz: 0.0 - ixy,
            inertia_zx: iyz,
        }
    } else {
        BladeTipBody {
            lag_offset: tip("cm_loc")?,
            axial_offset: tip("cm_axial")?,
            flap_offset: 0.0,
            inertia_xx: izz,
            inertia_yy: iyy,
            inertia_zz: ixx,
            inertia_xy: iyz,
            inertia_yz: ixy,
            inertia_zx: izx,
        }
    };
    let springs = if tower { wires(&main)? } else { Vec::new() };
    let (sections, with_torsion) = section_table(
        files.section_properties_file,
        &multipliers,
        tower,
        precone == 0.0,
        &mut not_modelled,
    )?;
    let torsion = with_torsion && !sections.is_empty();
    if !torsion && (tip_body != BladeTipBody::default() || !springs.is_empty()) {
        not_modelled.push(NotModelled {
            name: "tip_body".to_string(),
            value: Value::Text(format!("{tip_body:?}; {} springs", springs.len())),
            reason: PRECONE,
        });
    }
    Ok(Imported {
        request: BladeRequest {
            beam: BladeBeam {
                length: radius - hub,
                hub_radius: hub,
                pitch: angle("bl_thp")?,
                precone,
                tip_mass,
                tip_body: torsion.then_some(tip_body),
                springs: (torsion && !springs.is_empty()).then_some(springs),
            },
            sections,
            rpm: if rpm != 0.0 {
                vec![0.0, rpm]
            } else {
                vec![0.0]
            },
            bending: "both",
            root: root.as_str(),
        },
        not_modelled,
    })
}

/// A tower's tension wires (`tow_support` 1) as springs at their nodes' stations: each set
/// of `n_wires` wires of stiffness `wire_stfness` at `th_wire` to the tower axis adds
/// `n k cos² θ` in each lateral direction (BModes' own reduction, as pyBmodes applies it).
fn wires(main: &Lines<'_>) -> Result<Vec<BladeSpring>, ImportError> {
    let support = main.optional(&["tow_support"])?.map_or(0.0, |(_, v)| v);
    let Some((line, n)) = main.optional(&["n_attachments"])? else {
        return Ok(Vec::new());
    };
    if support != 1.0 || n == 0.0 {
        return Ok(Vec::new());
    }
    if !(n.fract() == 0.0 && (1.0..=2.0).contains(&n)) {
        return Err(main.error(line, format!("n_attachments {n}: 0, 1 or 2")));
    }
    let n = n as usize;
    let get = |name: &str| -> Result<Vec<f64>, ImportError> {
        main.numbers(name, n)?
            .map(|(_, v)| v)
            .ok_or_else(|| main.error(line, format!("no line gives {n} values of {name}")))
    };
    let (count, nodes, stiffness, angle) = (
        get("n_wires")?,
        get("node_attach")?,
        get("wire_stfness")?,
        get("th_wire")?,
    );
    let el_loc = element_nodes(main)?;
    (0..n)
        .map(|i| {
            let node = nodes[i];
            if !(node.fract() == 0.0 && node >= 2.0 && (node as usize) <= el_loc.len()) {
                return Err(main.error(
                    line,
                    format!(
                        "node_attach {node}: a node of the mesh, 2 to {}",
                        el_loc.len()
                    ),
                ));
            }
            Ok(BladeSpring {
                station: el_loc[node as usize - 1],
                stiffness: count[i] * stiffness[i] * angle[i].to_radians().cos().powi(2),
            })
        })
        .collect()
}

/// BModes' mesh nodes `el_loc` (the line after the one naming them), `nselt + 1` of them.
fn element_nodes(main: &Lines<'_>) -> Result<Vec<f64>, ImportError> {
    let (line, n) = main.number(&["nselt"])?;
    let at = main
        .position("el_loc")
        .ok_or_else(|| main.error(line, "no el_loc line after nselt"))?;
    let text = main.line(at + 1, "the el_loc values")?;
    let values: Option<Vec<f64>> = text
        .split_whitespace()
        .map(crate::import::text::parse)
        .collect();
    match values {
        Some(v) if v.len() as f64 == n + 1.0 => Ok(v),
        _ => Err(main.error(
            at + 1,
            format!("expected nselt + 1 = {} el_loc values", n + 1.0),
        )),
    }
}

/// The section table, every multiplier applied (a tower's as BModes overwrites it: its edge
/// columns its flap ones, no twist and no offsets), and whether its torsion columns are
/// carried (not with a precone: they go to `not_modelled`).
fn section_table(
    text: &str,
    multipliers: &[f64],
    tower: bool,
    torsion: bool,
    not_modelled: &mut Vec<NotModelled>,
) -> Result<(Vec<BladeSection>, bool), ImportError> {
    let file = Lines::new("section_properties_file", text);
    let (count_line, count) = file.number(&["n_secs"])?;
    if !(count >= 2.0 && count.fract() == 0.0 && count <= crate::import::MAX_STATIONS as f64) {
        return Err(file.error(
            count_line,
            format!(
                "n_secs must be a whole number of sections from 2 to {}; got {count}",
                crate::import::MAX_STATIONS
            ),
        ));
    }
    let header_line = file.position("sec_loc").ok_or_else(|| {
        file.error(
            0,
            "no header line naming the columns (sec_loc str_tw tw_iner mass_den …)",
        )
    })?;
    let header = file.line(header_line, "the column names")?;
    let names: Vec<String> = header.split_whitespace().map(str::to_string).collect();
    let mut at = [0; 13];
    for (slot, name) in at.iter_mut().zip(COLUMNS) {
        *slot = names
            .iter()
            .position(|n| n.eq_ignore_ascii_case(name))
            .ok_or_else(|| {
                file.error(
                    header_line,
                    format!(
                        "expected the column names, {name} among them; found {:?}",
                        header.trim()
                    ),
                )
            })?;
    }
    let rows = file.rows(header_line + 2, count as usize, &names)?;
    // Column `k` of COLUMNS, its multiplier applied (from mass_den on).
    let column = |k: usize| -> Vec<f64> {
        let m = if k >= 3 { multipliers[k - 3] } else { 1.0 };
        rows.iter().map(|r| r[at[k]] * m).collect()
    };
    let zero = vec![0.0; rows.len()];
    let (twist, inertia_twist) = if tower {
        (zero.clone(), zero.clone())
    } else {
        (column(1), column(2))
    };
    if inertia_twist != twist {
        not_modelled.push(NotModelled {
            name: "tw_iner".to_string(),
            value: Value::Column(inertia_twist),
            reason: "the inertia axes' twist differs from the structural twist: BModes' \
                     equations (as pyBmodes solves them) and docs/model.md §14 take the \
                     inertia axes at the structural twist",
        });
    }
    let (flap_iner, flap) = (column(4), column(6));
    let (edge_iner, edge) = if tower {
        (flap_iner.clone(), flap.clone())
    } else {
        (column(5), column(7))
    };
    let offset = |k: usize| if tower { zero.clone() } else { column(k) };
    let (cg, sc, tc) = (offset(10), offset(11), offset(12));
    let (gj, ea, mass, station) = (column(8), column(9), column(3), column(0));
    if !torsion {
        for (k, values) in [
            (4, &flap_iner),
            (5, &edge_iner),
            (8, &gj),
            (9, &ea),
            (10, &cg),
            (11, &sc),
            (12, &tc),
        ] {
            not_modelled.push(NotModelled {
                name: COLUMNS[k].to_string(),
                value: Value::Column(values.clone()),
                reason: PRECONE,
            });
        }
    }
    Ok((
        (0..rows.len())
            .map(|i| BladeSection {
                station: station[i],
                twist: twist[i],
                mass_per_length: mass[i],
                flap_stiffness: flap[i],
                edge_stiffness: edge[i],
                torsion: torsion.then(|| TorsionColumns {
                    torsion_stiffness: gj[i],
                    axial_stiffness: ea[i],
                    flap_inertia: flap_iner[i],
                    edge_inertia: edge_iner[i],
                    cg_offset: cg[i],
                    tension_centre_offset: tc[i] - sc[i],
                }),
            })
            .collect(),
        torsion,
    ))
}
