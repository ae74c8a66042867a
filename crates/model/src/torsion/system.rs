//! The matrices of `docs/model.md` §14 on any of the three methods, and their modes.
//!
//! The bending basis carries `v` and `w` (DOFs interleaved, as §11), its axial partner
//! ([`crate::basis::axial::partner`]) carries `u` and, a second time, `φ`: the twist's
//! equation is second order like the stretching's. `M q̈ + (K_0 + γ² K_Ω) q = 0`, all three
//! assembled once; each speed is one combination and a dense symmetric-definite solve,
//! through the stiffness's factor when it is positive definite (the axial stiffness spreads
//! the spectrum over ten orders of magnitude; the inverted problem finds the lowest modes, as
//! [`crate::coupled`] does). The factor leaves their eigenvalues about `ε κ(K)` off, so each
//! is then its vector's Rayleigh quotient, the elastic energy summed over its rows (`K_0` is
//! assembled from them): accurate to about `ε n²`.

use faer::{Mat, Side};

use crate::basis::axial::{AxialBasis, partner};
use crate::basis::profiled::cell_edges;
use crate::basis::{Discretization, ShapeValues};
use crate::error::ModelError;
use crate::mac::ModeVector;
use crate::quadrature::composite;
use crate::solve::{congruence, scaled, symmetric_eigen, unit_scale};
use crate::torsion::Blade;

/// Gauss points per cell over the bending basis's own: the twist enters through `sin θ` and
/// `cos θ`, and the offsets multiply the linear columns, so the integrands are not the
/// polynomials the basis's own rule is exact for.
const EXTRA_POINTS: usize = 2;

/// A row of a tip rigid-body term: `(global DOF, coefficient)` pairs.
type Row = Vec<(usize, f64)>;

/// Eigenvalues and their coefficient vectors.
type Pairs = (Vec<f64>, Vec<Vec<f64>>);

/// The four fields of §14, in the order a mode's shares are given.
pub const FIELDS: [&str; 4] = ["lag", "flap", "twist", "axial"];

/// Work of one speed's solve for `n` DOFs ([`crate::work`] units): the factor, the
/// congruence and a dense symmetric eigen-solve.
pub fn modes_cost(n: usize) -> f64 {
    (n as f64).powi(3)
}

/// Work of assembling on a discretisation: every integration point adds the outer product of
/// the shape functions it touches.
pub fn assembly_cost(
    discretization: &Discretization,
    stations: usize,
    root: crate::problem::Root,
) -> f64 {
    let points = (discretization.integration_point_count()
        + stations * discretization.points_per_cell())
        * (discretization.points_per_cell() + EXTRA_POINTS)
        / discretization.points_per_cell();
    let touched = 2 * discretization.band_width() + 2 * partner_width(discretization);
    (points * touched * touched) as f64 + 4.0 * (dofs(discretization, root) as f64).powi(2)
}

/// The number of axial (and twist) shape functions one point touches.
fn partner_width(discretization: &Discretization) -> usize {
    match *discretization {
        Discretization::Amm { modes } => modes,
        Discretization::Fem { .. } => 3,
        Discretization::Pim { support_nodes, .. } => support_nodes,
    }
}

/// The DOFs of the §14 system on `root`: `2 n_b + 2 n_a`.
pub fn dofs(discretization: &Discretization, root: crate::problem::Root) -> usize {
    let axial = match *discretization {
        Discretization::Amm { modes } => modes,
        Discretization::Fem { elements } => 2 * elements,
        Discretization::Pim { nodes, .. } => nodes.saturating_sub(1),
    };
    2 * discretization.dofs_with(root) + 2 * axial
}

/// One mode of §14.
#[derive(Debug, Clone, PartialEq)]
pub struct TorsionMode {
    /// `λ = (ω T)²`; negative is a divergence.
    pub eigenvalue: f64,
    /// Shares of the kinetic energy of `v`, `w`, `φ` and `u` ([`FIELDS`]), summing to 1.
    pub shares: [f64; 4],
    /// The generalised coordinates `q` (for shapes).
    pub coefficients: Vec<f64>,
    /// The mode in the mass's coordinates, for tracking by the MAC.
    pub vector: ModeVector,
}

impl TorsionMode {
    /// The field with the largest share: its index into [`FIELDS`].
    pub fn family(&self) -> usize {
        (0..4)
            .max_by(|&a, &b| self.shares[a].total_cmp(&self.shares[b]))
            .unwrap_or(0)
    }
}

/// The assembled §14 system of one blade on one discretisation.
pub struct TorsionSystem {
    bending: Box<dyn crate::basis::Basis>,
    axial: AxialBasis,
    /// `n_b`: DOFs of one bending field.
    bending_dofs: usize,
    /// `n_a`: DOFs of `u` (and of `φ`).
    axial_dofs: usize,
    mass: Mat<f64>,
    /// `L` of `M = L Lᵀ`.
    mass_factor: Mat<f64>,
    elastic: Mat<f64>,
    centrifugal: Mat<f64>,
    /// `2 n_b + 2 n_a`: the coefficients' length (the solve's own is `2 n_b` when the twist
    /// and the stretching are held, [`crate::torsion::Fields::Bending`]).
    full_dofs: usize,
    /// The tip body's `d_z`, which is modelled at rest only.
    flap_offset: f64,
    /// `K_0 = Σ c r rᵀ`: the elastic energy's rows (strain combinations at the integration
    /// points, the springs), for the eigenvalues' Rayleigh quotients.
    energy: Vec<(f64, Row)>,
    /// A hinged root without springs: at rest its two rigid rotations are exact modes.
    rigid_at_rest: bool,
    /// ... and spinning too, when there is no hub and no offset anywhere (`docs/model.md`
    /// §13): the lag rotation at `λ = 0`, the flap rotation at `λ = γ²`.
    rigid_spinning: bool,
}

impl TorsionSystem {
    /// Assembles `M`, `K_0` and `K_Ω` of `docs/model.md` §14 (the energies there, term by
    /// term; the tip body and the springs at their points).
    pub fn assemble(discretization: &Discretization, blade: &Blade) -> Result<Self, ModelError> {
        crate::work::charge(assembly_cost(
            discretization,
            blade.stations().len(),
            blade.root,
        ))?;
        let bending = discretization.build_with(blade.root)?;
        let axial = partner(discretization)?;
        let (nb, na) = (bending.dofs(), axial.dofs());
        let n = 2 * nb + 2 * na;
        let (v, w) = (|d: usize| 2 * d, |d: usize| 2 * d + 1);
        let u = |d: usize| 2 * nb + d;
        let phi = |d: usize| 2 * nb + na + d;
        let mut mass = Mat::<f64>::zeros(n, n);
        let mut elastic = Mat::<f64>::zeros(n, n);
        let mut centrifugal = Mat::<f64>::zeros(n, n);
        let per_cell = discretization.points_per_cell();
        let points = composite(
            &cell_edges(bending.as_ref(), per_cell, blade.stations()),
            per_cell + EXTRA_POINTS,
        );
        let (mut b, mut a) = (ShapeValues::default(), ShapeValues::default());
        // Adds `f · x_i y_j` and its transpose (once on the diagonal block's own pairs).
        fn add(
            m: &mut Mat<f64>,
            f: f64,
            (ri, xi): (&[usize], &[f64]),
            (rj, yj): (&[usize], &[f64]),
        ) {
            for (&i, &x) in ri.iter().zip(xi) {
                for (&j, &y) in rj.iter().zip(yj) {
                    m[(i, j)] += f * x * y;
                }
            }
        }
        fn both(m: &mut Mat<f64>, f: f64, x: (&[usize], &[f64]), y: (&[usize], &[f64])) {
            add(m, f, x, y);
            add(m, f, y, x);
        }
        let mut rows = [(); 4].map(|_| Vec::<usize>::new());
        // The elastic energy `½ Σ c (r·q)²`: its rows, kept for the Rayleigh quotients.
        let mut energy: Vec<(f64, Row)> = Vec::new();
        for p in &points {
            let beta = p.beta;
            bending.evaluate(beta, &mut b);
            axial.evaluate(beta, &mut a);
            let s = blade.at(beta);
            let (sin, cos) = s.angle.sin_cos();
            let (dvv, dvw, dww) = (
                s.flap * sin * sin + s.edge * cos * cos,
                (s.edge - s.flap) * sin * cos,
                s.flap * cos * cos + s.edge * sin * sin,
            );
            let r = blade.hub + beta;
            let tension = blade.tension(beta);
            let wt = p.weight;
            rows[0] = b.dofs.iter().map(|&d| v(d)).collect();
            rows[1] = b.dofs.iter().map(|&d| w(d)).collect();
            rows[2] = a.dofs.iter().map(|&d| u(d)).collect();
            rows[3] = a.dofs.iter().map(|&d| phi(d)).collect();
            let (rv, rw, ru, rp) = (&rows[0][..], &rows[1][..], &rows[2][..], &rows[3][..]);
            let (bv, bs, bc) = (&b.value[..], &b.slope[..], &b.curvature[..]);
            let (av, as_) = (&a.value[..], &a.slope[..]);
            // The elastic energy as signed squares of strain combinations: bending (D of §11),
            // stretching and its coupling through the tension centre, ½a(u'² − 2ε_t κ_c u'),
            // as `[u', v'', w''] A [u', v'', w'']ᵀ`, and the twist, ½ g φ'².
            let at = -s.axial * s.tension;
            let constitutive = [
                [s.axial, at * cos, at * sin],
                [at * cos, dvv, dvw],
                [at * sin, dvw, dww],
            ];
            let strains: [Row; 3] = [
                ru.iter().copied().zip(as_.iter().copied()).collect(),
                rv.iter().copied().zip(bc.iter().copied()).collect(),
                rw.iter().copied().zip(bc.iter().copied()).collect(),
            ];
            let (values, vectors) = symmetric3(constitutive);
            for (value, vector) in values.iter().zip(vectors) {
                if *value != 0.0 {
                    let row = strains
                        .iter()
                        .zip(vector)
                        .flat_map(|(strain, e)| strain.iter().map(move |&(i, x)| (i, e * x)))
                        .collect();
                    energy.push((wt * value, row));
                }
            }
            if s.torsion != 0.0 {
                energy.push((
                    wt * s.torsion,
                    rp.iter().copied().zip(as_.iter().copied()).collect(),
                ));
            }
            // Rotation: tension, the lag softening, the propeller moment, the c.g. couplings.
            add(&mut centrifugal, wt * tension, (rv, bs), (rv, bs));
            add(&mut centrifugal, wt * tension, (rw, bs), (rw, bs));
            add(&mut centrifugal, -wt * s.mass, (rv, bv), (rv, bv));
            let propeller = (s.edge_inertia - s.flap_inertia) * (cos * cos - sin * sin);
            add(&mut centrifugal, wt * propeller, (rp, av), (rp, av));
            let mg = wt * s.mass * s.cg;
            both(&mut centrifugal, mg * sin, (rv, bv), (rp, av));
            both(&mut centrifugal, -mg * r * sin, (rv, bs), (rp, av));
            both(&mut centrifugal, mg * r * cos, (rw, bs), (rp, av));
            // Kinetic energy.
            add(&mut mass, wt * s.mass, (rv, bv), (rv, bv));
            add(&mut mass, wt * s.mass, (rw, bv), (rw, bv));
            add(&mut mass, wt * s.mass, (ru, av), (ru, av));
            add(
                &mut mass,
                wt * (s.flap_inertia + s.edge_inertia),
                (rp, av),
                (rp, av),
            );
            both(&mut mass, -mg * sin, (rv, bv), (rp, av));
            both(&mut mass, mg * cos, (rw, bv), (rp, av));
        }
        // The tip body: its centre of mass moves by
        // (u − d_y v' − d_z w', v + a v' − d_z φ, w + a w' + d_y φ), it turns by (φ, −w', v').
        bending.evaluate(1.0, &mut b);
        axial.evaluate(1.0, &mut a);
        let (dy, ax, dz) = blade.tip_offsets;
        let mu = blade.tip_mass;
        // A row `(global DOF, coefficient)` of one field's shape values.
        let field = |map: &dyn Fn(usize) -> usize, dofs: &[usize], vals: &[f64], f: f64| -> Row {
            dofs.iter()
                .zip(vals)
                .map(|(&d, &x)| (map(d), f * x))
                .collect()
        };
        let moved: Vec<f64> = b
            .value
            .iter()
            .zip(&b.slope)
            .map(|(x, y)| x + ax * y)
            .collect();
        let tx = [
            field(&u, &a.dofs, &a.value, 1.0),
            field(&v, &b.dofs, &b.slope, -dy),
            field(&w, &b.dofs, &b.slope, -dz),
        ]
        .concat();
        let ty = [
            field(&v, &b.dofs, &moved, 1.0),
            field(&phi, &a.dofs, &a.value, -dz),
        ]
        .concat();
        let tz = [
            field(&w, &b.dofs, &moved, 1.0),
            field(&phi, &a.dofs, &a.value, dy),
        ]
        .concat();
        let ox = field(&phi, &a.dofs, &a.value, 1.0);
        let oy = field(&w, &b.dofs, &b.slope, -1.0);
        let oz = field(&v, &b.dofs, &b.slope, 1.0);
        let outer = |m: &mut Mat<f64>, f: f64, x: &[(usize, f64)], y: &[(usize, f64)]| {
            for &(i, xi) in x {
                for &(j, yj) in y {
                    m[(i, j)] += f * xi * yj;
                }
            }
        };
        for t in [&tx, &ty, &tz] {
            outer(&mut mass, mu, t, t);
        }
        let [jxx, jyy, jzz, jxy, jyz, jzx] = blade.tip_inertia;
        let omega = [&ox, &oy, &oz];
        let tensor = [[jxx, jxy, jzx], [jxy, jyy, jyz], [jzx, jyz, jzz]];
        for (i, oi) in omega.iter().enumerate() {
            for (j, oj) in omega.iter().enumerate() {
                outer(&mut mass, tensor[i][j], oi, oj);
            }
        }
        // Its in-plane softening (its pull is in the tension).
        outer(&mut centrifugal, -mu, &ty, &ty);
        for &(station, k) in &blade.springs {
            bending.evaluate(station, &mut b);
            for map in [v, w] {
                energy.push((k, field(&map, &b.dofs, &b.value, 1.0)));
            }
        }
        // K_0 = Σ c r rᵀ over the energy's rows.
        for (c, row) in &energy {
            outer(&mut elastic, *c, row, row);
        }
        // Fields::Bending: the twist and the stretching held at zero, their rows and columns
        // dropped.
        let locked = blade.fields == crate::torsion::Fields::Bending;
        if locked {
            let keep = 2 * nb;
            for (_, row) in &mut energy {
                row.retain(|&(i, _)| i < keep);
            }
            let cut = |m: &Mat<f64>| m.submatrix(0, 0, keep, keep).to_owned();
            mass = cut(&mass);
            elastic = cut(&elastic);
            centrifugal = cut(&centrifugal);
        }
        // `M = L Lᵀ`, once: the mass does not depend on the speed.
        let mass_factor = mass
            .llt(Side::Lower)
            .map_err(|e| ModelError::MassNotPositiveDefinite(format!("{e:?}")))?
            .L()
            .to_owned();
        Ok(Self {
            bending,
            axial,
            bending_dofs: nb,
            axial_dofs: na,
            mass,
            mass_factor,
            elastic,
            centrifugal,
            full_dofs: n,
            flap_offset: dz,
            energy,
            rigid_at_rest: blade.root == crate::problem::Root::Pinned && blade.springs.is_empty(),
            rigid_spinning: blade.root == crate::problem::Root::Pinned
                && blade.springs.is_empty()
                && blade.hub == 0.0
                && !blade.has_offsets(),
        })
    }

    /// The number of generalised coordinates solved for.
    pub fn dofs(&self) -> usize {
        self.mass.nrows()
    }

    /// `K(γ) = K_0 + γ² K_Ω`.
    pub fn stiffness(&self, gamma: f64) -> Mat<f64> {
        let g2 = gamma * gamma;
        Mat::from_fn(self.dofs(), self.dofs(), |i, j| {
            self.elastic[(i, j)] + g2 * self.centrifugal[(i, j)]
        })
    }

    /// The lowest `k` modes at the speed ratio `γ = Ω T`, ascending.
    pub fn modes(&self, gamma: f64, k: usize) -> Result<Vec<TorsionMode>, ModelError> {
        let n = self.dofs();
        if k == 0 || k > n {
            return Err(ModelError::invalid(
                "num_frequencies",
                format!("must be between 1 and the DOF count {n}, got {k}"),
            ));
        }
        if !gamma.is_finite() {
            return Err(ModelError::invalid("angular_speed", "must be finite"));
        }
        crate::torsion::check_flap_offset(self.flap_offset, &[gamma])?;
        crate::work::charge(modes_cost(n))?;
        let stiffness = self.stiffness(gamma);
        let lower = &self.mass_factor;
        // Through the factor of K + σM: σ = 0 when K is positive definite, else the first of
        // 1, 16, 256, 4096 (λ's scale: a blade's lowest modes are of order 1–1e3) that makes it
        // so (a hinge's rigid modes, a softened lag mode); the direct form for a divergence.
        let found = [0.0, 1.0, 16.0, 256.0, 4096.0]
            .iter()
            .find_map(|&shift| inverted(&self.mass, &stiffness, k, shift));
        let (values, coefficients) = match found {
            Some(found) => found?,
            None => {
                let a = congruence(lower, &stiffness);
                let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
                let (values, y) = symmetric_eigen(a.as_ref())?;
                let q = (0..k)
                    .map(|m| {
                        let mut q = y.col(m).to_owned();
                        lower
                            .transpose()
                            .solve_upper_triangular_in_place(q.as_mut());
                        q.iter().copied().collect()
                    })
                    .collect();
                (values[..k].to_vec(), q)
            }
        };
        if values.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::EigenSolverFailed(
                "a non-finite eigenvalue (the section's groups are out of range)".into(),
            ));
        }
        // Each eigenvalue as its vector's Rayleigh quotient, the elastic part summed from the
        // energy's rows: the factor's round-off (about ε κ(K), growing as the fourth power of
        // the mesh) leaves the vector accurate to first order and so the quotient to second.
        let g2 = gamma * gamma;
        let vectors = Mat::from_fn(n, coefficients.len(), |i, m| coefficients[m][i]);
        let (mass, centrifugal) = (&self.mass * &vectors, &self.centrifugal * &vectors);
        let quadratic = |product: &Mat<f64>, m: usize| -> f64 {
            (0..n).map(|i| vectors[(i, m)] * product[(i, m)]).sum()
        };
        let mut pairs: Vec<(f64, Vec<f64>)> = coefficients
            .into_iter()
            .enumerate()
            .map(|(m, q)| {
                let elastic: f64 = self
                    .energy
                    .iter()
                    .map(|(c, row)| c * row.iter().map(|&(i, x)| x * q[i]).sum::<f64>().powi(2))
                    .sum();
                let rayleigh = (elastic + g2 * quadratic(&centrifugal, m)) / quadratic(&mass, m);
                (rayleigh, q)
            })
            .collect();
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (mut values, coefficients): (Vec<f64>, Vec<Vec<f64>>) = pairs.into_iter().unzip();
        // A hinge's rigid rotations are exact modes (`docs/model.md` §13): at rest `λ = 0`
        // twice; spinning without hub or offsets, the lag one at 0 and the flap one at `γ²`.
        // The solve returns them with round-off; each is taken for its exact value where the
        // nearest computed one is within 1e-6 of its distance to the next nearest.
        let exact: &[f64] = if self.rigid_at_rest && gamma == 0.0 {
            &[0.0, 0.0]
        } else if self.rigid_spinning {
            &[0.0, gamma * gamma]
        } else {
            &[]
        };
        let mut taken: Vec<usize> = Vec::new();
        for (t, &target) in exact.iter().enumerate() {
            // The next mode is the first past this target's own repeats still to be taken.
            let repeats = exact[t..].iter().filter(|&&x| x == target).count();
            let mut order: Vec<usize> = (0..values.len()).filter(|i| !taken.contains(i)).collect();
            order.sort_by(|&a, &b| {
                (values[a] - target)
                    .abs()
                    .total_cmp(&(values[b] - target).abs())
            });
            if let (Some(&nearest), Some(&next)) = (order.first(), order.get(repeats))
                && (values[nearest] - target).abs() <= 1e-6 * (values[next] - target).abs()
            {
                values[nearest] = target;
                taken.push(nearest);
            }
        }
        Ok(values
            .into_iter()
            .zip(coefficients)
            .map(|(eigenvalue, q)| self.mode(eigenvalue, q, lower))
            .collect())
    }

    fn mode(&self, eigenvalue: f64, q: Vec<f64>, lower: &Mat<f64>) -> TorsionMode {
        let (nb, na) = (self.bending_dofs, self.axial_dofs);
        let n = q.len();
        // Fields held rigid have no rows: their energy is zero.
        let block = |dofs: Vec<usize>| -> f64 {
            let dofs: Vec<usize> = dofs.into_iter().filter(|&i| i < n).collect();
            dofs.iter()
                .map(|&i| {
                    dofs.iter()
                        .map(|&j| q[i] * self.mass[(i, j)] * q[j])
                        .sum::<f64>()
                })
                .sum()
        };
        let energies = [
            block((0..nb).map(|d| 2 * d).collect()),
            block((0..nb).map(|d| 2 * d + 1).collect()),
            block((0..na).map(|d| 2 * nb + na + d).collect()),
            block((0..na).map(|d| 2 * nb + d).collect()),
        ];
        let total: f64 = energies.iter().sum();
        // (An empty block sums to −0.0: a held field's share is a plain 0.)
        let shares = energies.map(|e| {
            if total > 0.0 && e > 0.0 {
                (e / total).min(1.0)
            } else {
                0.0
            }
        });
        let y: Vec<f64> = (0..n)
            .map(|i| (i..n).map(|j| lower[(j, i)] * q[j]).sum())
            .collect();
        let mut coefficients = q;
        coefficients.resize(self.full_dofs, 0.0);
        TorsionMode {
            eigenvalue,
            shares,
            coefficients,
            vector: ModeVector::real(0, y),
        }
    }

    /// `(v, w, φ, u)` of coefficients `q` at `β`.
    pub fn shape_at(&self, q: &[f64], beta: f64) -> [f64; 4] {
        let (mut b, mut a) = (ShapeValues::default(), ShapeValues::default());
        self.bending.evaluate(beta, &mut b);
        self.axial.evaluate(beta, &mut a);
        let nb = self.bending_dofs;
        let field = |s: &ShapeValues, map: &dyn Fn(usize) -> usize| -> f64 {
            s.dofs
                .iter()
                .zip(&s.value)
                .map(|(&d, &x)| x * q[map(d)])
                .sum()
        };
        [
            field(&b, &|d| 2 * d),
            field(&b, &|d| 2 * d + 1),
            field(&a, &|d| 2 * nb + self.axial_dofs + d),
            field(&a, &|d| 2 * nb + d),
        ]
    }
}

/// The lowest `k` eigenpairs of `K q = λ M q` through `K + σM = R Rᵀ` (the largest
/// `1/(λ + σ)` of `R⁻¹ M R⁻ᵀ`), or `None` when `K + σM` is not positive definite.
fn inverted(
    mass: &Mat<f64>,
    stiffness: &Mat<f64>,
    k: usize,
    shift: f64,
) -> Option<Result<Pairs, ModelError>> {
    let n = mass.nrows();
    let stiffness = &Mat::from_fn(n, n, |i, j| stiffness[(i, j)] + shift * mass[(i, j)]);
    let (unit, _) = scaled(stiffness.as_ref());
    let r = unit.llt(Side::Lower).ok()?.L().to_owned();
    let c = congruence(&r, mass);
    let c = Mat::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
    let (mu, v) = match symmetric_eigen(c.as_ref()) {
        Ok(eigen) => eigen,
        Err(err) => return Some(Err(err)),
    };
    if mu[n - k] <= 0.0 {
        return None;
    }
    let scale = unit_scale(stiffness.as_ref());
    let (values, vectors) = (0..k)
        .map(|m| {
            let column = n - 1 - m;
            let mut q = v.col(column).to_owned();
            r.transpose().solve_upper_triangular_in_place(q.as_mut());
            (
                scale / mu[column] - shift,
                q.iter().copied().collect::<Vec<f64>>(),
            )
        })
        .unzip();
    Some(Ok((values, vectors)))
}

/// Eigenvalues and unit eigenvectors of a symmetric 3×3 matrix by cyclic Jacobi rotations
/// (to round-off): `a = Σ λ_k e_k e_kᵀ`.
fn symmetric3(mut a: [[f64; 3]; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let mut e = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..32 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let size = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off <= f64::EPSILON * 1e-3 * size || off == 0.0 {
            break;
        }
        for (p, r) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][r] == 0.0 {
                continue;
            }
            let theta = (a[r][r] - a[p][p]) / (2.0 * a[p][r]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let (c, s) = (1.0 / (t * t + 1.0).sqrt(), t / (t * t + 1.0).sqrt());
            // a ← Jᵀ a J with J the rotation in the (p, r) plane.
            for k in 0..3 {
                let (akp, akr) = (a[k][p], a[k][r]);
                a[k][p] = c * akp - s * akr;
                a[k][r] = s * akp + c * akr;
            }
            for k in 0..3 {
                let (apk, ark) = (a[p][k], a[r][k]);
                a[p][k] = c * apk - s * ark;
                a[r][k] = s * apk + c * ark;
            }
            for row in &mut e {
                let (ep, er) = (row[p], row[r]);
                row[p] = c * ep - s * er;
                row[r] = s * ep + c * er;
            }
        }
    }
    let vectors = [0, 1, 2].map(|k| [e[0][k], e[1][k], e[2][k]]);
    ([a[0][0], a[1][1], a[2][2]], vectors)
}
