//! The blade of `docs/model.md` §14 from a plain-text description, its lowest modes printed a
//! line each: frequency in Hz, family, and the lag, flap, twist and axial shares. The bench
//! `bench/certtest.py` writes the description from a BModes deck (read by pyBmodes' own
//! reader) and runs pyBmodes beside it.
//!
//! ```text
//! length 33.25        m (the flexible length)
//! hub 1.75            m
//! rpm 120
//! method fem 160      or pim NODES, amm MODES
//! modes 14
//! tip M DY A JXX JYY JZZ JXY JYZ JZX      (optional; SI, docs/model.md §14's frame)
//! spring STATION K                         (any number; N/m in each lateral direction)
//! section STATION TWIST MASS EI_FLAP EI_EDGE GJ EA I_FLAP I_EDGE CG_OFFSET TC_OFFSET
//! ```
//!
//! `cargo run --release -p spinmodes-model --example torsion_blade -- FILE`

use spinmodes_model::Discretization;
use spinmodes_model::problem::Root;
use spinmodes_model::torsion::system::{FIELDS, TorsionSystem};
use spinmodes_model::torsion::{Blade, PhysicalSection, PhysicalSpring, PhysicalTipBody};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: torsion_blade FILE")?;
    let text = std::fs::read_to_string(path)?;
    let (mut length, mut hub, mut rpm, mut modes) = (1.0, 0.0, 0.0, 12);
    let mut method = Discretization::Fem { elements: 160 };
    let (mut sections, mut springs, mut tip) = (Vec::new(), Vec::new(), PhysicalTipBody::default());
    for line in text.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        let Some((&key, rest)) = words.split_first() else {
            continue;
        };
        let nums = || -> Result<Vec<f64>, std::num::ParseFloatError> {
            rest.iter().map(|w| w.parse::<f64>()).collect()
        };
        match key {
            "length" => length = nums()?[0],
            "hub" => hub = nums()?[0],
            "rpm" => rpm = nums()?[0],
            "modes" => modes = nums()?[0] as usize,
            "method" => {
                let n: usize = rest[1].parse()?;
                method = match rest[0] {
                    "fem" => Discretization::Fem { elements: n },
                    "pim" => Discretization::Pim {
                        nodes: n,
                        support_nodes: 4,
                        gauss_points: 4,
                    },
                    _ => Discretization::Amm { modes: n },
                };
            }
            "tip" => {
                let v = nums()?;
                tip = PhysicalTipBody {
                    mass: v[0],
                    lag_offset: v[1],
                    axial_offset: v[2],
                    inertia: [v[3], v[4], v[5], v[6], v[7], v[8]],
                };
            }
            "spring" => {
                let v = nums()?;
                springs.push(PhysicalSpring {
                    station: v[0],
                    stiffness: v[1],
                });
            }
            "section" => {
                let v = nums()?;
                sections.push(PhysicalSection {
                    station: v[0],
                    twist: v[1],
                    mass_per_length: v[2],
                    flap_stiffness: v[3],
                    edge_stiffness: v[4],
                    torsion_stiffness: v[5],
                    axial_stiffness: v[6],
                    flap_inertia: v[7],
                    edge_inertia: v[8],
                    cg_offset: v[9],
                    tension_offset: v[10],
                });
            }
            _ => return Err(format!("unknown line {line:?}").into()),
        }
    }
    let (blade, scales) =
        Blade::from_physical(length, hub, 0.0, &sections, tip, &springs, Root::Clamped)?;
    let start = std::time::Instant::now();
    let system = TorsionSystem::assemble(&method, &blade)?;
    let gamma = rpm * std::f64::consts::PI / 30.0 * scales.time;
    let found = system.modes(gamma, modes)?;
    let seconds = start.elapsed().as_secs_f64();
    for m in &found {
        let hz = m.eigenvalue.sqrt() / scales.time / (2.0 * std::f64::consts::PI);
        let s = m.shares;
        println!(
            "{hz:.6} {} {:.3} {:.3} {:.3} {:.3}",
            FIELDS[m.family()],
            s[0],
            s[1],
            s[2],
            s[3]
        );
    }
    eprintln!("{} DOFs, {seconds:.3} s", system.dofs());
    Ok(())
}
