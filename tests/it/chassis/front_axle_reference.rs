//! With the pitch inertia `M1 a b` (dynamic index 1) the front axle of the rigid chassis moves
//! as the paper's eq. (1) mass `m1` on its tyres, whatever the rear axle does. Checked against
//! an independent RK4 integration of that single-degree-of-freedom axle,
//! `m1 y'' = F_tyres(y, y', x = v t) - m1 g`, over the same terrain and tyre law, for a block
//! low enough (1 cm) that the pitch stays small (the decoupling is exact only to first order in
//! the pitch angle).

use boomdyn::chassis::{
    run_crossing, ChassisWorld, CrossingConfig, Terrain, TyreLaw, WorldOptions,
};
use boomdyn::model::{load_model, GRAVITY};
use boomdyn::reference::rk4;

/// rapier's symplectic Euler with the force held over a 0.25 ms step against RK4 at 0.05 ms:
/// first-order error of about `dt / contact time` ~ 0.1 %, and the pitch nonlinearity
/// (`theta^2` ~ 1e-5): 1 % of the peak. The force itself jumps where a contact opens (the
/// damper), so it is compared by its peak; the displacement, continuous, sample by sample.
const TOL_FRACTION: f64 = 0.01;

#[test]
fn front_axle_is_the_papers_sdof() {
    let mut model = load_model(None).unwrap();
    model.obstacle.height = 0.01;
    let speed = crate::support::mps(4.0 / 3.6);
    let dt = 2.5e-4;
    let mut config = CrossingConfig::defaults(&model, speed);
    config.dt = dt;
    config.duration = 1.0;
    let crossing = run_crossing(&model, &config).unwrap();
    let world = ChassisWorld::new(
        &model,
        &WorldOptions {
            speed,
            dt,
            with_obstacle: true,
        },
    )
    .unwrap();
    let terrain: Terrain = *world.terrain();
    let radius = model.chassis.wheel_radius;
    let law = TyreLaw::per_wheel_of_axle(model.sprayer.tyre_stiffness, model.sprayer.tyre_damping);
    let m1 = model.sprayer.front_axle_mass;
    let y0 = radius - law.static_deflection(0.5 * m1 * GRAVITY);
    let tyre_force = |t: f64, y: f64, vy: f64| -> f64 {
        let (contacts, _) = terrain.contacts([speed.m_per_s() * t, y], radius).unwrap();
        2.0 * contacts
            .iter()
            .flatten()
            .map(|c| law.force(c, [speed.m_per_s(), vy])[1])
            .sum::<f64>()
    };
    let h = 5e-5;
    let steps = (1.0 / h) as usize;
    let mut reference = Vec::new();
    rk4::integrate(
        |t, x, dx| {
            dx[0] = x[1];
            dx[1] = (tyre_force(t, x[0], x[1]) - m1 * GRAVITY) / m1;
        },
        0.0,
        &[y0, 0.0],
        h,
        steps,
        |t, x| reference.push((t, tyre_force(t, x[0], x[1]) - m1 * GRAVITY, x[0] - y0)),
    );
    let peak_ref = reference.iter().fold(0.0f64, |m, r| m.max(r.1));
    assert!(
        peak_ref > 1000.0,
        "the block must load the axle: {peak_ref} N"
    );
    let peak = crossing.summary.front.peak_force_n;
    assert!(
        (peak - peak_ref).abs() < TOL_FRACTION * peak_ref,
        "peak dynamic force {peak} N, reference {peak_ref} N"
    );
    // displacement at the rapier samples (every `stride`-th reference sample)
    let stride = (dt / h).round() as usize;
    let rise_ref = reference.iter().fold(0.0f64, |m, r| m.max(r.2.abs()));
    let mut worst = 0.0f64;
    for (k, &y) in crossing.front.axle_y.iter().enumerate() {
        let Some(&(t, _, yr)) = reference.get(k * stride) else {
            break;
        };
        assert!((t - crossing.time[k]).abs() < 1e-9);
        worst = worst.max((y - yr).abs());
    }
    assert!(
        worst < TOL_FRACTION * rise_ref,
        "largest axle displacement difference {worst} m against a reference range {rise_ref} m"
    );
}
