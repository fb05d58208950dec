//! The output interval only thins history.csv: the equilibrium and the wave response are
//! computed from every time step, so they are identical (bit for bit) whatever the interval,
//! and the rows two runs share are the same rows.

use planing::io::presets::{preset, regular_wave};
use planing::run::run_case;

#[test]
fn results_do_not_depend_on_the_output_interval() {
    let run = |interval: f64| {
        let mut f = preset("fridsma-b").unwrap();
        f.wave = Some(regular_wave(0.111, 3.0));
        f.numerics.sections = 40;
        f.numerics.dt_s = 0.002;
        f.numerics.duration_s = Some(6.0);
        f.numerics.output_interval_s = interval;
        run_case(&f.resolve().unwrap()).unwrap()
    };
    let fine = run(0.002);
    let coarse = run(0.05);
    let (a, b) = (fine.response.unwrap(), coarse.response.unwrap());
    assert_eq!(a.heave_rao, b.heave_rao);
    assert_eq!(a.pitch_rao, b.pitch_rao);
    assert_eq!(a.cg_accel_g, b.cg_accel_g);
    assert_eq!(a.bow_accel_g, b.bow_accel_g);
    assert_eq!(fine.equilibrium.trim_deg, coarse.equilibrium.trim_deg);
    // Both runs stop at the same step (the steady-state test sees every step); the coarse
    // history keeps every 25th row of the fine one.
    assert_eq!(fine.march.steps, coarse.march.steps);
    assert_eq!(fine.history.len() as u64, fine.march.steps + 1);
    assert_eq!(coarse.history.len() as u64, fine.march.steps / 25 + 1);
    for row in &coarse.history {
        let twin = fine
            .history
            .iter()
            .find(|r| (r.t_s - row.t_s).abs() < 1e-9)
            .unwrap();
        assert_eq!(twin.rise_m, row.rise_m);
        assert_eq!(twin.bow_accel_g, row.bow_accel_g);
    }
}
