//! The distributed radial-spring tyre: its flat-ground static deflection against the point
//! tyre's, its force over the block's edge against an independent geometric sum, the rate of
//! its equivalent deflection, and the spring-count convergence of the crossing's first lobe.

use boomdyn::chassis::{
    run_crossing, CrossingConfig, DamperOnset, RadialSprings, StepBlock, Terrain, TyreContact,
    TyreLaw, TyreModel, WheelTyre,
};

const RADIUS: f64 = 0.45;

/// Rounding only: the same sum evaluated by another algorithm (segment intersections and
/// bisection for the inverse), ~1e-13 of the force per operation over a few hundred rays.
const INDEPENDENT_SUM_TOL: f64 = 1e-9;

/// Rate error allowed at the default spring count, m/s: through the front tyre's damper
/// (c1 / 2 = 1341 N s/m) 0.01 m/s is 13 N, 0.1 % of the first lobe's peak.
const RATE_CONVERGENCE_M_S: f64 = 0.01;

/// The spring-count convergence the default count is documented to meet.
const SPRING_COUNT_CONVERGENCE: f64 = 0.01;

fn front_tyre(count: usize) -> WheelTyre {
    let model = boomdyn::model::load_model(None).unwrap();
    let law = TyreLaw::per_wheel_of_axle(model.sprayer.tyre_stiffness, model.sprayer.tyre_damping);
    WheelTyre {
        law,
        static_deflection: 0.008,
        model: TyreModel {
            contact: TyreContact::RadialSprings(RadialSprings { count }),
            damper_onset: DamperOnset::Immediate,
        },
    }
}

/// Hub height on flat ground at which the tyre carries `load` at rest (bisection).
fn static_height(tyre: &WheelTyre, load: f64) -> f64 {
    let flat = Terrain { block: None };
    let (mut lo, mut hi) = (0.5 * RADIUS, RADIUS);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        let f = tyre.force(&flat, [0.0, mid], [0.0, 0.0], RADIUS).unwrap()[1];
        if f > load {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The midpoint rule's error on the compressed arc: `R cos(theta) - (R - d)` has curvature
/// `R cos(theta)` (error `h^2/24` of its integral) and kinks of slope `R sin(theta0)` at both
/// ends (at most `s h^2 / 8` each); against `Phi ~ (2/3) R theta0^3` that is
/// `(1/8 + 3/8) (h / theta0)^2` of the sum, and `Phi ~ d^(3/2)` makes it `1/3 (h/theta0)^2` of
/// the deflection.
#[test]
fn flat_ground_static_deflection_converges_to_the_point_tyres_at_second_order() {
    let model = boomdyn::model::load_model(None).unwrap();
    let tyre = front_tyre(8);
    let load = 0.5 * model.sprayer.front_axle_mass * boomdyn::model::GRAVITY;
    let point = tyre.law.static_deflection(load);
    let theta0 = boomdyn::chassis::contact_half_angle(point, RADIUS);
    let mut errors = Vec::new();
    for count in [45, 90, 180, 360, 720, 1440] {
        let tyre = front_tyre(count);
        let d = RADIUS - static_height(&tyre, load);
        let h = std::f64::consts::PI / count as f64;
        let bound = (h / theta0).powi(2) / 3.0;
        let err = (d - point).abs() / point;
        assert!(
            err <= bound,
            "{count} springs: error {err:.3e} > {bound:.3e}"
        );
        errors.push(err);
    }
    assert!(errors[5] < errors[0] / 16.0, "{errors:?}");
}

fn block() -> Terrain {
    Terrain {
        block: Some(StepBlock {
            leading_edge: 0.3,
            length: 0.1,
            height: 0.1,
        }),
    }
}

/// Distance along the ray from `o` in direction `u` to the segment `a..b`, if hit.
fn ray_segment(o: [f64; 2], u: [f64; 2], a: [f64; 2], b: [f64; 2]) -> Option<f64> {
    let e = [b[0] - a[0], b[1] - a[1]];
    let det = u[0] * (-e[1]) - u[1] * (-e[0]);
    if det.abs() < 1e-300 {
        return None;
    }
    let r = [a[0] - o[0], a[1] - o[1]];
    let t = (r[0] * (-e[1]) - r[1] * (-e[0])) / det;
    let s = (u[0] * r[1] - u[1] * r[0]) / det;
    (t >= 0.0 && (0.0..=1.0).contains(&s)).then_some(t)
}

/// The radial-spring force at rest, computed straightforwardly: each ray against the ground
/// line and the block's four sides, the vector sum, the inverse of the flat-ground sum by
/// bisection, `k d_eq` along the sum.
fn independent_force(count: usize, hub: [f64; 2], k: f64) -> [f64; 2] {
    let (x0, x1, h) = (0.3, 0.4, 0.1);
    let sides = [
        ([x0, 0.0], [x0, h]),
        ([x0, h], [x1, h]),
        ([x1, h], [x1, 0.0]),
        ([x0, 0.0], [x1, 0.0]),
    ];
    let pi = std::f64::consts::PI;
    let mut p = [0.0; 2];
    for j in 0..count {
        let th = -pi / 2.0 + (j as f64 + 0.5) * pi / count as f64;
        let u = [th.sin(), -th.cos()];
        let mut t = ray_segment(hub, u, [-10.0, 0.0], [10.0, 0.0]).unwrap_or(f64::INFINITY);
        for (a, b) in sides {
            if let Some(s) = ray_segment(hub, u, a, b) {
                t = t.min(s);
            }
        }
        let delta = (RADIUS - t).max(0.0);
        p[0] -= pi / count as f64 * delta * u[0];
        p[1] -= pi / count as f64 * delta * u[1];
    }
    let m = p[0].hypot(p[1]);
    // flat ground: the rays within theta0 = acos(1 - d/R), each `R - (R - d)/cos` long
    let phi = |d: f64| {
        let t0 = (1.0 - d / RADIUS).acos();
        2.0 * RADIUS * t0.sin() - 2.0 * (RADIUS - d) * t0
    };
    let (mut lo, mut hi) = (0.0, RADIUS);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if phi(mid) < m {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let d = 0.5 * (lo + hi);
    [k * d * p[0] / m, k * d * p[1] / m]
}

#[test]
fn force_over_the_block_edge_equals_an_independent_geometric_sum() {
    let count = boomdyn::chassis::DEFAULT_RADIAL_SPRINGS;
    let tyre = front_tyre(count);
    let terrain = block();
    // climbing the leading edge, on the corner, on top and coming off the trailing edge
    for hub in [
        [0.0, 0.44],
        [0.05, 0.46],
        [0.2, 0.52],
        [0.3, 0.54],
        [0.35, 0.545],
        [0.5, 0.5],
        [0.7, 0.44],
    ] {
        let mine = tyre.force(&terrain, hub, [0.0, 0.0], RADIUS).unwrap();
        let theirs = independent_force(count, hub, tyre.law.stiffness);
        let scale = theirs[0].hypot(theirs[1]).max(1.0);
        for i in 0..2 {
            assert!(
                (mine[i] - theirs[i]).abs() < INDEPENDENT_SUM_TOL * scale,
                "hub {hub:?}: {mine:?} vs {theirs:?}"
            );
        }
        assert!(mine[1] > 0.0, "hub {hub:?} is in contact");
    }
}

/// On flat ground the equivalent deflection's rate is the hub's approach speed `-v_y`, to the
/// discretisation: the relative deflection error `e <= (1/3) (h / theta0)^2` (see above) enters
/// the central difference over +-`RATE_WINDOW_M` as at most `2 e d / (2 w)`.
#[test]
fn deflection_rate_on_flat_ground_is_the_approach_speed() {
    let springs = RadialSprings {
        count: boomdyn::chassis::DEFAULT_RADIAL_SPRINGS,
    };
    let flat = Terrain { block: None };
    let v = [1.67, -0.3];
    let d = 0.008;
    let c = springs
        .contact(&flat, [0.0, RADIUS - d], v, RADIUS)
        .unwrap()
        .unwrap();
    let theta0 = boomdyn::chassis::contact_half_angle(d, RADIUS);
    let h = std::f64::consts::PI / springs.count as f64;
    let e = (h / theta0).powi(2) / 3.0;
    let bound = 2.0 * e * d / (2.0 * boomdyn::chassis::RATE_WINDOW_M);
    assert!(
        (c.deflection_rate - 0.3).abs() <= bound,
        "{} vs 0.3 (bound {bound:.2e})",
        c.deflection_rate
    );
}

/// Over the edge the rate at the default count is within `RATE_CONVERGENCE_M_S` of the rate
/// with 16 times the springs.
#[test]
fn deflection_rate_over_the_edge_converges_with_the_spring_count() {
    let terrain = block();
    let v = [1.67, 0.4];
    let n = boomdyn::chassis::DEFAULT_RADIAL_SPRINGS;
    for hub in [[0.05, 0.46], [0.2, 0.52], [0.5, 0.5]] {
        let rate = |count: usize| {
            RadialSprings { count }
                .contact(&terrain, hub, v, RADIUS)
                .unwrap()
                .unwrap()
                .deflection_rate
        };
        let (coarse, fine) = (rate(n), rate(16 * n));
        assert!(
            (coarse - fine).abs() <= RATE_CONVERGENCE_M_S,
            "hub {hub:?}: {coarse} vs {fine}"
        );
    }
}

#[test]
fn first_lobe_converges_with_the_spring_count() {
    let model = boomdyn::model::load_model(None).unwrap();
    let lobe = |count: usize| {
        let mut config = CrossingConfig::defaults(&model, crate::support::mps(8.0 / 3.6));
        config.duration = 1.0;
        config.tyre.contact = TyreContact::RadialSprings(RadialSprings { count });
        let s = run_crossing(&model, &config).unwrap().summary.front;
        (s.first_lobe_peak_n, s.impulse_n_s)
    };
    let (p1, i1) = lobe(boomdyn::chassis::DEFAULT_RADIAL_SPRINGS);
    let (p2, i2) = lobe(2 * boomdyn::chassis::DEFAULT_RADIAL_SPRINGS);
    assert!(
        (p1 - p2).abs() < SPRING_COUNT_CONVERGENCE * p2,
        "peak {p1} vs {p2}"
    );
    assert!(
        (i1 - i2).abs() < SPRING_COUNT_CONVERGENCE * i2,
        "impulse {i1} vs {i2}"
    );
}
