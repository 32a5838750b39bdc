//! How numbers are written for people and for other tools: no negative zero in JSON or text,
//! no rounding noise as a tick, whole numbers on a count axis. (The library has no unit tests
//! of its own: its test build would compile it again.)

use launcher::output::json::{fixed, pretty};
use launcher::output::plots::{caption_size, count_tick, ticks_over};

#[test]
fn negative_zeros_lose_their_sign_and_other_numbers_keep_it() {
    let v = serde_json::json!({"a": -0.0, "b": [1.5, -0.0, -2.0], "c": {"d": -0.0}});
    let text = pretty(&v);
    assert!(!text.contains("-0.0"), "{text}");
    let back: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(back["b"][2], serde_json::json!(-2.0));
    assert_eq!(back["c"]["d"], serde_json::json!(0.0));
    assert_eq!(fixed(-1e-6, 4), "0.0000");
    assert_eq!(fixed(-0.25, 2), "-0.25");
    assert_eq!(fixed(0.0, 1), "0.0");
}

#[test]
fn a_tick_within_rounding_of_zero_is_zero_and_others_keep_their_value() {
    let over_mm = ticks_over(2e-3);
    assert_eq!(over_mm(&-1.3877787807814457e-17), "0");
    assert_eq!(over_mm(&5e-3), "0.005");
    assert_eq!(over_mm(&-1e-3), "-0.001");
    // A genuinely small axis keeps its small ticks.
    let over_nm = ticks_over(2e-9);
    assert_eq!(over_nm(&5e-10), "5.00e-10");
    assert_eq!(count_tick(&3.0), "3");
    assert_eq!(count_tick(&2.5), "");
}

/// A title fits its figure's width: a long one is set smaller (down to 11 px), a short one at
/// 18 px.
#[test]
fn a_long_title_is_set_small_enough_to_fit() {
    assert_eq!(caption_size("Rocket travel along the ramp", 836), 18);
    let long = "Ground compression under the supports, under A: all 14 cases, coloured by rocket_mass (also varied: elevation_deg)";
    let size = caption_size(long, 836);
    assert!((11..18).contains(&size), "{size}");
    // At about 0.5 em a character the title is no wider than the area.
    assert!(0.5 * size as f64 * long.chars().count() as f64 <= 836.0);
}
