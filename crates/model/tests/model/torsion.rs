//! Bending, torsion and stretching with section offsets (`docs/model.md` §14, issue 27) against
//! an independent strong-form check, and the identities that tie §14 to §11.
//!
//! The check shoots §14's strong form on `[u, N, v, v', M_v, V_v, w, w', M_w, V_w, φ, Q_φ]`
//! (the axial force `N`, the moments `M`, the shears `V`, the torque `Q_φ = g φ'`; the tension
//! as a thirteenth state) by RK4 from the clamped root, six shots for the six unknown root
//! values, orthonormalised every sixteenth of the span and at every station, and finds where
//! the 6×6 determinant of the free tip's conditions changes sign. At each point it solves the
//! 3×3 constitutive system for `(u', v'', w'')` from `(N, M_v, M_w)`. Two step sizes and
//! Richardson's extrapolation. Its own columns and interpolation, no basis, no assembly.

use spinmodes_model::Discretization;
use spinmodes_model::problem::Root;
use spinmodes_model::torsion::system::TorsionSystem;
use spinmodes_model::torsion::{Blade, Fields, PhysicalBlade, PhysicalSection, PhysicalTipBody};

/// The test's table: per station `[β, θ°, m, e_f, e_e, g, a, k_f², k_e², ε_g, ε_t]`.
type Table = Vec<[f64; 11]>;

fn column(table: &Table, k: usize, x: f64) -> f64 {
    let i = (1..table.len())
        .find(|&i| x <= table[i][0])
        .unwrap_or(table.len() - 1);
    let (a, b) = (table[i - 1], table[i]);
    a[k] + (b[k] - a[k]) * (x - a[0]) / (b[0] - a[0])
}

#[derive(Clone, Copy)]
struct Groups {
    hub: f64,
    tip: f64,
    gamma: f64,
}

/// The 6×6 tip determinant at `λ` with `steps` RK4 steps per unit length.
fn tip_determinant(table: &Table, g: Groups, lambda: f64, steps: usize) -> f64 {
    let g2 = g.gamma * g.gamma;
    // c(0) = ∫₀¹ m (δ + ξ) dξ + μ (δ + 1), Simpson per piece (exact for the linear m).
    let mut c0 = g.tip * (g.hub + 1.0);
    for w in table.windows(2) {
        let (a, b) = (w[0][0], w[1][0]);
        let f = |x: f64| column(table, 2, x) * (g.hub + x);
        c0 += (b - a) / 6.0 * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b));
    }
    let rhs = |x: f64, y: &[f64; 13]| -> [f64; 13] {
        let c = |k| column(table, k, x);
        let (theta, m, ef, ee, gj, ea) = (c(1).to_radians(), c(2), c(3), c(4), c(5), c(6));
        let (jf, je, eg, et) = (m * c(7), m * c(8), c(9), c(10));
        let (s, co) = theta.sin_cos();
        let (dvv, dvw, dww) = (
            ef * s * s + ee * co * co,
            (ee - ef) * s * co,
            ef * co * co + ee * s * s,
        );
        // [N, M_v, M_w] = A [u', v'', w''].
        let a = [
            [ea, -ea * et * co, -ea * et * s],
            [-ea * et * co, dvv, dvw],
            [-ea * et * s, dvw, dww],
        ];
        let b = [y[1], y[4], y[8]];
        let d3 = |m: [[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        let da = d3(a);
        let cramer = |k: usize| {
            let mut m = a;
            for (r, row) in m.iter_mut().enumerate() {
                row[k] = b[r];
            }
            d3(m) / da
        };
        let (du, v2, w2) = (cramer(0), cramer(1), cramer(2));
        let r = g.hub + x;
        let t = y[12];
        let (u, v, dv, w, dw, phi, torque) = (y[0], y[2], y[3], y[6], y[7], y[10], y[11]);
        let p = (je - jf) * (co * co - s * s);
        [
            du,
            -lambda * m * u,
            dv,
            v2,
            y[5] + g2 * (t * dv - m * r * eg * s * phi),
            (lambda + g2) * m * (v - eg * s * phi),
            dw,
            w2,
            y[9] + g2 * (t * dw + m * r * eg * co * phi),
            lambda * m * (w + eg * co * phi),
            torque / gj,
            g2 * (p * phi + m * eg * s * v + m * r * eg * (co * dw - s * dv))
                - lambda * ((jf + je) * phi - m * eg * s * v + m * eg * co * w),
            -m * r,
        ]
    };
    // Six shots: unit N, M_v, V_v, M_w, V_w, Q_φ at the root.
    let unknown = [1, 4, 5, 8, 9, 11];
    let mut shots: Vec<[f64; 13]> = unknown
        .iter()
        .map(|&k| {
            let mut y = [0.0; 13];
            y[k] = 1.0;
            y[12] = c0;
            y
        })
        .collect();
    let mut edges: Vec<f64> = (0..=16).map(|i| i as f64 / 16.0).collect();
    edges.extend(table.iter().map(|r| r[0]));
    edges.sort_by(f64::total_cmp);
    edges.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    for w in edges.windows(2) {
        let (a, b) = (w[0], w[1]);
        let n = ((b - a) * steps as f64).ceil() as usize;
        crate::common::rk4_shots(rhs, &mut shots, (a, b, n), 12);
    }
    // The free tip with a point mass μ: N = λμu, M = 0, V_v = −(λ + γ²)μ v, V_w = −λμ w, Q = 0.
    let rows = shots
        .iter()
        .map(|y| {
            vec![
                y[1] - lambda * g.tip * y[0],
                y[4],
                y[5] + (lambda + g2) * g.tip * y[2],
                y[8],
                y[9] + lambda * g.tip * y[6],
                y[11],
            ]
        })
        .collect();
    crate::common::det(rows)
}

/// The strong form's lowest `k` frequencies `ω = sqrt(λ)`, Richardson-extrapolated.
fn strong_form(table: &Table, g: Groups, k: usize) -> Vec<f64> {
    let roots = |steps: usize| {
        // λ + γ² > 0: scan ω_s = sqrt(λ + γ²).
        let det = |ws: f64| tip_determinant(table, g, ws * ws - g.gamma * g.gamma, steps);
        crate::common::scan_roots(det, 0.2, |x| x * 1.002 + 0.0005, 60, k)
            .into_iter()
            .map(|ws| (ws * ws - g.gamma * g.gamma).sqrt())
            .collect::<Vec<f64>>()
    };
    let (coarse, fine) = (roots(300), roots(600));
    coarse
        .iter()
        .zip(&fine)
        .map(|(c, f)| f + (f - c) / 15.0)
        .collect()
}

/// The library's blade of the same table (SI with `L = 1`, `m_0 = EI_0 = 1`).
fn library(table: &Table, g: Groups) -> Blade {
    let sections: Vec<PhysicalSection> = table
        .iter()
        .map(|r| PhysicalSection {
            station: r[0],
            twist: r[1],
            mass_per_length: r[2],
            flap_stiffness: r[3],
            edge_stiffness: r[4],
            torsion_stiffness: r[5],
            axial_stiffness: r[6],
            flap_inertia: r[7] * r[2],
            edge_inertia: r[8] * r[2],
            cg_offset: r[9],
            tension_offset: r[10],
        })
        .collect();
    let tip = PhysicalTipBody {
        mass: g.tip,
        ..Default::default()
    };
    Blade::from_physical(PhysicalBlade {
        length: 1.0,
        hub_radius: g.hub,
        pitch: 0.0,
        sections: &sections,
        tip,
        springs: &[],
        root: Root::Clamped,
        fields: Fields::All,
    })
    .unwrap()
    .0
}

/// A uniform blade with offsets and a linear twist, and a three-station blade whose every
/// column varies.
fn cases() -> Vec<(&'static str, Table, Groups)> {
    let uniform = vec![
        [0.0, 10.0, 1.0, 1.0, 8.0, 0.4, 2e3, 2e-4, 2e-3, 0.03, 0.015],
        [1.0, 30.0, 1.0, 1.0, 8.0, 0.4, 2e3, 2e-4, 2e-3, 0.03, 0.015],
    ];
    let table = vec![
        [0.0, 15.0, 1.0, 1.0, 12.0, 0.6, 3e3, 3e-4, 3e-3, 0.0, 0.0],
        [0.4, 8.0, 0.7, 0.5, 7.0, 0.3, 2e3, 2e-4, 2.5e-3, 0.04, -0.01],
        [
            1.0, -2.0, 0.4, 0.15, 2.5, 0.08, 8e2, 1e-4, 1.5e-3, 0.02, 0.01,
        ],
    ];
    let g = |hub, tip, gamma| Groups { hub, tip, gamma };
    vec![
        ("uniform, at rest", uniform.clone(), g(0.0, 0.0, 0.0)),
        ("uniform, hub 0.1, γ 4", uniform, g(0.1, 0.0, 4.0)),
        (
            "table, tip mass 0.05, γ 0",
            table.clone(),
            g(0.05, 0.05, 0.0),
        ),
        (
            "table, hub 0.05, tip mass 0.05, γ 3",
            table,
            g(0.05, 0.05, 3.0),
        ),
    ]
}

#[test]
fn fem_and_pim_agree_with_the_strong_form_of_section_14() {
    let k = 6;
    for (name, table, g) in cases() {
        let exact = strong_form(&table, g, k);
        let blade = library(&table, g);
        for (method, bar) in [
            // The bar is 2e-7; measured, 1.3e-9 for both (the eigenvalues are their
            // vectors' Rayleigh quotients: before, round-off held them at 2.6e-8 and 4.1e-8).
            (Discretization::Fem { elements: 200 }, 5e-9),
            (
                Discretization::Pim {
                    nodes: 201,
                    support_nodes: 4,
                    gauss_points: 4,
                },
                5e-9,
            ),
            (Discretization::Fem { elements: 20 }, 1e-4),
        ] {
            let system = TorsionSystem::assemble(&method, &blade).unwrap();
            let modes = system.modes(g.gamma, k).unwrap();
            let worst = modes
                .iter()
                .zip(&exact)
                .map(|(m, e)| (m.eigenvalue.sqrt() - e).abs() / e)
                .fold(0.0, f64::max);
            eprintln!("{name}, {method:?}: worst {worst:.1e}");
            for (i, (m, e)) in modes.iter().zip(&exact).enumerate() {
                let w = m.eigenvalue.sqrt();
                let err = (w - e).abs() / e;
                assert!(
                    err < bar,
                    "{name}, {} {method:?} mode {i}: {w} against the strong form's {e} ({err:e})",
                    ["lag", "flap", "twist", "axial"][m.family()]
                );
            }
        }
        // Rayleigh–Ritz on the clamped–free modes and the rod modes: bounds from above.
        let system = TorsionSystem::assemble(&Discretization::Amm { modes: 14 }, &blade).unwrap();
        for (m, e) in system.modes(g.gamma, k).unwrap().iter().zip(&exact) {
            let w = m.eigenvalue.sqrt();
            assert!(
                w > e * (1.0 - 1e-9) && w < e * 1.01,
                "{name}, AMM 14: {w} against {e}"
            );
        }
        eprintln!("{name}: {exact:?}");
    }
}

/// A blade and its copy in other units with the same dimensionless groups (`docs/model.md`
/// §14): lengths × 3, masses per length × 7, stiffnesses × 11 (so `EA` × 11/9, inertias per
/// length × 63, offsets × 3, the tip body's mass × 21 and inertia × 189, a spring × 11/27)
/// give the same `λ`, at rest and spinning; and so does the bending alone (`Fields::Bending`,
/// a tower's table) with the top body's fore-aft offset, at rest.
#[test]
fn an_answer_does_not_depend_on_the_units() {
    let (s, p, q) = (3.0, 7.0, 11.0);
    let table = cases()[3].1.clone();
    let make = |s: f64, p: f64, q: f64, fields: Fields, dz: f64| {
        let sections: Vec<PhysicalSection> = table
            .iter()
            .map(|r| PhysicalSection {
                station: r[0],
                twist: r[1],
                mass_per_length: p * r[2],
                flap_stiffness: q * r[3],
                edge_stiffness: q * r[4],
                torsion_stiffness: q * r[5],
                axial_stiffness: q * r[6] / (s * s),
                flap_inertia: p * s * s * r[7] * r[2],
                edge_inertia: p * s * s * r[8] * r[2],
                cg_offset: s * r[9],
                tension_offset: s * r[10],
            })
            .collect();
        let tip = PhysicalTipBody {
            mass: p * s * 0.05,
            lag_offset: s * 0.01,
            axial_offset: s * 0.02,
            flap_offset: s * dz,
            inertia: [1e-4, 2e-4, 3e-4, 1e-5, 0.0, -2e-5].map(|j| p * s.powi(3) * j),
        };
        let springs = [spinmodes_model::torsion::PhysicalSpring {
            station: 0.5,
            stiffness: q / s.powi(3) * 20.0,
        }];
        let (blade, scales) = Blade::from_physical(PhysicalBlade {
            length: s,
            hub_radius: s * 0.05,
            pitch: 5.0,
            sections: &sections,
            tip,
            springs: &springs,
            root: Root::Clamped,
            fields,
        })
        .unwrap();
        (
            TorsionSystem::assemble(&Discretization::Fem { elements: 20 }, &blade).unwrap(),
            scales,
        )
    };
    // All four fields at rest and spinning; the bending alone (a tower's table) at rest with
    // the top body's fore-aft offset.
    for (fields, dz, gammas) in [
        (Fields::All, 0.0, &[0.0, 3.0][..]),
        (Fields::Bending, 0.03, &[0.0][..]),
    ] {
        let (one, unit) = make(1.0, 1.0, 1.0, fields, dz);
        let (other, scaled) = make(s, p, q, fields, dz);
        assert!((scaled.time / unit.time - (p / q).sqrt() * s * s).abs() < 1e-12);
        for &gamma in gammas {
            let (a, b) = (one.modes(gamma, 8).unwrap(), other.modes(gamma, 8).unwrap());
            for (x, y) in a.iter().zip(&b) {
                assert!(
                    (x.eigenvalue - y.eigenvalue).abs() < 1e-11 * x.eigenvalue,
                    "γ {gamma}: {} against {}",
                    x.eigenvalue,
                    y.eigenvalue
                );
                assert_eq!(x.family(), y.family());
            }
        }
    }
}

/// The graded rectangle's section (`docs/model.md` §14, `torsion::graded_rectangle`): a
/// homogeneous square's twist modes are Saint-Venant's, `ω_n = (2n − 1)π/2L sqrt(GJ/ρI_p)`
/// with `J = 0.1406 b h³`, `I_p = (b h³ + h b³)/12`; a graded thin strip's torsion stiffness is
/// `(b h³/3) 12 ∫G ζ² dζ` by the test's own quadrature of the power law.
#[test]
fn the_graded_rectangle_twists_as_saint_venant_says() {
    use spinmodes_model::material::{BendingAxis, GradedMaterial, PAPER_CERAMIC, PAPER_METAL};
    use spinmodes_model::problem::Beam;
    use spinmodes_model::torsion::{graded_rectangle, rectangle_torsion_factor};
    assert!((rectangle_torsion_factor(1.0) - 0.1406).abs() < 1e-4);
    assert!((rectangle_torsion_factor(1e4) - 1.0 / 3.0).abs() < 1e-4);
    assert_eq!(rectangle_torsion_factor(0.5), rectangle_torsion_factor(2.0));
    let beam = Beam {
        length: 5.0,
        width: 0.4,
        thickness: 0.4,
        hub_radius: 0.0,
        tip_mass: 0.0,
    };
    let metal = GradedMaterial::new(PAPER_METAL, PAPER_METAL, 1.0).unwrap();
    let nu = 0.3;
    let rows = graded_rectangle(&metal, &beam, [nu, nu], BendingAxis::MidPlane);
    let (blade, scales) = Blade::from_physical(PhysicalBlade {
        length: 5.0,
        hub_radius: 0.0,
        pitch: 0.0,
        sections: &rows,
        tip: PhysicalTipBody::default(),
        springs: &[],
        root: Root::Clamped,
        fields: Fields::All,
    })
    .unwrap();
    let system = TorsionSystem::assemble(&Discretization::Fem { elements: 100 }, &blade).unwrap();
    let (e, rho, b, h): (f64, f64, f64, f64) = (7.0e10, 2707.0, 0.4, 0.4);
    let gj = e / (2.0 * (1.0 + nu)) * rectangle_torsion_factor(1.0) * b * h.powi(3);
    let ip = rho * (b * h.powi(3) + h * b.powi(3)) / 12.0;
    let twists: Vec<f64> = system
        .modes(0.0, 12)
        .unwrap()
        .iter()
        .filter(|m| m.family() == 2)
        .map(|m| m.eigenvalue.sqrt() / scales.time)
        .collect();
    for (n, w) in twists.iter().take(2).enumerate() {
        let exact = (2 * n + 1) as f64 * std::f64::consts::PI / 10.0 * (gj / ip).sqrt();
        assert!(
            (w / exact - 1.0).abs() < 1e-7,
            "twist {n}: {w} against {exact}"
        );
    }
    assert!(!twists.is_empty());
    // A graded thin strip (b = 20 h, N = 1, the paper's constituents, ν 0.3 and 0.33).
    let strip = Beam {
        width: 2.0,
        thickness: 0.1,
        ..beam
    };
    let graded = GradedMaterial::new(PAPER_CERAMIC, PAPER_METAL, 1.0).unwrap();
    let [row, _] = graded_rectangle(&graded, &strip, [0.3, 0.33], BendingAxis::MidPlane);
    let shear = |zeta: f64| {
        let v = zeta + 0.5; // the ceramic fraction, N = 1
        let e = 7.0e10 + (1.51e11 - 7.0e10) * v;
        e / (2.0 * (1.0 + 0.33 + (0.3 - 0.33) * v))
    };
    let n = 2000;
    let simpson: f64 = (0..=n)
        .map(|i| {
            let z = -0.5 + i as f64 / n as f64;
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * shear(z) * z * z
        })
        .sum::<f64>()
        / (3.0 * n as f64);
    let want = 12.0 * simpson * rectangle_torsion_factor(20.0) * 0.1f64.powi(3) * 2.0;
    assert!(
        (row.torsion_stiffness / want - 1.0).abs() < 1e-9,
        "{} against {want}",
        row.torsion_stiffness
    );
}

/// The closed-form frequency equation of a uniform cantilever (`EI w'''' = λ m w`, unit length)
/// carrying a rigid body at its tip: mass `μ` at `a` beyond the tip (and `d` across it, the
/// plane's own offset), rotary inertia `J` about its centre. With the tip's translation
/// `W = w + a w'` and its rotation `w'`, the free end's conditions are
/// `EI w''' + λ μ W = 0` and `−EI w'' + λ (μ a W + (J + μ d²) w') = 0`; `w = A(cosh βx −
/// cos βx) + B(sinh βx − sin βx)` (`β⁴ = λ / EI`) makes them a 2×2 determinant in `λ`.
fn tip_body_determinant(lambda: f64, ei: f64, mu: f64, a: f64, d: f64, j: f64) -> f64 {
    let beta = (lambda / ei).powf(0.25);
    let (ch, sh, c, s) = (beta.cosh(), beta.sinh(), beta.cos(), beta.sin());
    // Columns A, B: [w, w', w'', w'''] at x = 1.
    let col = [
        [
            ch - c,
            beta * (sh + s),
            beta * beta * (ch + c),
            beta.powi(3) * (sh - s),
        ],
        [
            sh - s,
            beta * (ch - c),
            beta * beta * (sh + s),
            beta.powi(3) * (ch + c),
        ],
    ];
    let rows: Vec<Vec<f64>> = (0..2)
        .map(|r| {
            col.iter()
                .map(|y| {
                    let big_w = y[0] + a * y[1];
                    if r == 0 {
                        ei * y[3] + lambda * mu * big_w
                    } else {
                        -ei * y[2] + lambda * (mu * a * big_w + (j + mu * d * d) * y[1])
                    }
                })
                .collect()
        })
        .collect();
    rows[0][0] * rows[1][1] - rows[0][1] * rows[1][0]
}

/// `Fields::Bending` (an ElastoDyn tower: no torsion columns) with a tip body: both planes of
/// a uniform cantilever against the closed-form frequency equation, the body's fore-aft offset
/// `d_z` acting in the flap plane only, the lowest three of each plane on FEM 200 and PIM 201
/// within 1e-9 (measured: 9.3e-10 and 1.8e-13); no twist or axial share in any mode; and the
/// offset refused at speed.
///
/// This heavy body (`μ = 0.8`) showed the dense solve's round-off floor, about `ε κ(K)` and
/// growing as the fourth power of the mesh (the first mode 3e-7 off on FEM 200), before the
/// eigenvalues were taken as their vectors' Rayleigh quotients from the energy's rows: now
/// 4.7e-13 there.
#[test]
fn a_bending_only_tower_with_its_top_body_meets_the_closed_form() {
    let (edge, mu, a, dz, jyy, jzz) = (2.0, 0.8, 0.05, 0.03, 0.01, 0.004);
    let row = |station: f64| PhysicalSection {
        station,
        mass_per_length: 1.0,
        flap_stiffness: 1.0,
        edge_stiffness: edge,
        ..Default::default()
    };
    let tip = PhysicalTipBody {
        mass: mu,
        axial_offset: a,
        flap_offset: dz,
        inertia: [0.002, jyy, jzz, 0.0, 0.0, 0.001],
        ..Default::default()
    };
    let (blade, _) = Blade::from_physical(PhysicalBlade {
        length: 1.0,
        hub_radius: 0.0,
        pitch: 0.0,
        sections: &[row(0.0), row(1.0)],
        tip,
        springs: &[],
        root: Root::Clamped,
        fields: Fields::Bending,
    })
    .unwrap();
    let roots = |ei: f64, d: f64, j: f64| {
        crate::common::scan_roots(
            |l| tip_body_determinant(l, ei, mu, a, d, j),
            0.05,
            |x| x * 1.002 + 0.0005,
            60,
            3,
        )
    };
    let flap: Vec<f64> = roots(1.0, dz, jyy);
    let lag: Vec<f64> = roots(edge, 0.0, jzz);
    for d in [crate::common::fem(200), crate::common::pim(201)] {
        let system = TorsionSystem::assemble(&d, &blade).unwrap();
        let modes = system.modes(0.0, 6).unwrap();
        for m in &modes {
            assert_eq!((m.shares[2], m.shares[3]), (0.0, 0.0), "{d:?}: {m:?}");
        }
        let mut got_flap: Vec<f64> = modes
            .iter()
            .filter(|m| m.family() == 1)
            .map(|m| m.eigenvalue)
            .collect();
        let mut got_lag: Vec<f64> = modes
            .iter()
            .filter(|m| m.family() == 0)
            .map(|m| m.eigenvalue)
            .collect();
        got_flap.truncate(3);
        got_lag.truncate(3);
        for (got, want) in [(&got_flap, &flap), (&got_lag, &lag)] {
            assert_eq!(got.len(), 3, "{d:?}: {modes:?}");
            for (g, w) in got.iter().zip(want.iter()) {
                assert!(
                    crate::common::relative(*g, *w) < 1e-9,
                    "{d:?}: λ {g} against {w}"
                );
            }
        }
        assert!(
            system.modes(0.5, 2).is_err(),
            "the fore-aft offset at speed"
        );
    }
    assert!(blade.check_speeds(&[0.0, 0.0]).is_ok());
    assert!(blade.check_speeds(&[0.0, 1.0]).is_err());
}
