//! The launch as equations for another tool (what an FMU exports): stepped by the tool's own
//! integrator it lands where `launcher simulate` does; its directional derivatives are
//! central differences of its own derivatives; a saved state restored replays bit for bit.

use launcher::launch::exchange::system;
use launcher::model::registry;
use launcher::{simulate, Case, Settings};

#[test]
fn stepping_the_exchange_reproduces_the_launch() {
    for name in ["paper", "complete", "complete_4"] {
        let model = registry::resolve(name, None).unwrap();
        let case = Case::reference();
        let launch = simulate(&case, model, &Settings::default()).unwrap();
        let mut sys = system(&case, model).unwrap();
        let mut t = 0.0;
        let mut steps = 0;
        while !sys.snapshot().terminated && steps < 1000 {
            t = sys.step_to(t + 1e-3, 1e-11).unwrap();
            steps += 1;
        }
        let events = sys.snapshot().events;
        let s = &launch.summary;
        let exit = events.exit_time_s.unwrap();
        let speed = events.exit_speed_m_s.unwrap();
        eprintln!(
            "{name}: exit {exit} against {}, speed {speed} against {}, release {:?} against {:?}",
            s.exit_time_s.unwrap(),
            s.exit_speed_m_s.unwrap(),
            events.release_time_s,
            s.release_time_s
        );
        assert!((exit / s.exit_time_s.unwrap() - 1.0).abs() < 1e-9);
        assert!((speed / s.exit_speed_m_s.unwrap() - 1.0).abs() < 1e-9);
        assert_eq!(t, exit);
    }
}
