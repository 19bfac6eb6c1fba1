//! The Weibull plot's fit of a batch's strengths (issue 33 §7): exact on points that lie on a
//! line, blind to the tablets' order, and near the modulus and scale a large batch was drawn with;
//! and the plot as the page gets it: the shown strengths' points, the fit beside what was drawn,
//! and no estimate of a parameter the link hides.

use tablet_crushing_lab::contact::{strengths_mpa, WeibullFit};
use tablet_crushing_lab::i18n::ENGLISH;
use tablet_crushing_lab::session::Session;

/// Benard's median rank of the i-th of n (1-based).
fn rank(i: usize, n: usize) -> f64 {
    (i as f64 - 0.3) / (n as f64 + 0.4)
}

#[test]
fn strengths_on_the_line_give_back_its_modulus_and_scale() {
    // σ_(i) = σ_0 (−ln(1 − P_i))^(1/m): every point on y = m (x − ln σ_0).
    let (m, s0, n) = (7.5, 3.2, 10);
    let strengths: Vec<f64> = (1..=n)
        .map(|i| s0 * (-(1.0 - rank(i, n)).ln()).powf(1.0 / m))
        .collect();
    let fit = WeibullFit::of(&strengths).unwrap();
    assert!((fit.modulus / m - 1.0).abs() < 1e-12, "{}", fit.modulus);
    assert!(
        (fit.scale_mpa / s0 - 1.0).abs() < 1e-12,
        "{}",
        fit.scale_mpa
    );
    for (i, s) in strengths.iter().enumerate() {
        assert!((fit.ln_strength[i] - s.ln()).abs() < 1e-15);
        let y = (-(1.0 - rank(i + 1, n)).ln()).ln();
        assert!((fit.ln_ln[i] - y).abs() < 1e-15);
    }
    // In any order, and with the weakest last, the same plot.
    let mut shuffled = strengths.clone();
    shuffled.reverse();
    shuffled.swap(2, 7);
    assert_eq!(WeibullFit::of(&shuffled), Some(fit));
}

#[test]
fn a_hand_worked_plot_of_three() {
    // Strengths 2, 3, 4 MPa: P = 0.7/3.4, 1.7/3.4, 2.7/3.4; slope and intercept by hand.
    let fit = WeibullFit::of(&[3.0, 4.0, 2.0]).unwrap();
    let x = [2f64.ln(), 3f64.ln(), 4f64.ln()];
    let y: Vec<f64> = [0.7, 1.7, 2.7]
        .iter()
        .map(|p: &f64| (-(1.0 - p / 3.4).ln()).ln())
        .collect();
    let (xm, ym) = (x.iter().sum::<f64>() / 3.0, y.iter().sum::<f64>() / 3.0);
    let sxy: f64 = (0..3).map(|i| (x[i] - xm) * (y[i] - ym)).sum();
    let sxx: f64 = x.iter().map(|v| (v - xm).powi(2)).sum();
    let m = sxy / sxx;
    assert!((fit.modulus - m).abs() < 1e-12);
    assert!((fit.scale_mpa - (xm - ym / m).exp()).abs() < 1e-12);
    for (got, want) in fit.ln_strength.iter().zip(x) {
        assert!((got - want).abs() < 1e-15, "{got} vs {want}");
    }
}

#[test]
fn large_batches_recover_what_they_were_drawn_with() {
    // 200 batches of 50 from Weibull(σ_0 = 4 MPa, m = 10): least squares on median ranks gives
    // on average m 9.65 and σ_0 4.008 at this size; a batch of 10 scatters far more (its fitted
    // m from 5.6 to 16.2 in 90 % of these seeds).
    let (mut m50, mut s50, mut m10_min, mut m10_max) = (0.0, 0.0, f64::INFINITY, 0f64);
    for seed in 0..200 {
        let s = strengths_mpa(4.0, 10.0, seed, 50).unwrap();
        let fit = WeibullFit::of(&s).unwrap();
        m50 += fit.modulus / 200.0;
        s50 += fit.scale_mpa / 200.0;
        let ten = WeibullFit::of(&s[..10]).unwrap();
        m10_min = m10_min.min(ten.modulus);
        m10_max = m10_max.max(ten.modulus);
    }
    assert!((m50 / 10.0 - 1.0).abs() < 0.05, "mean fitted modulus {m50}");
    assert!((s50 / 4.0 - 1.0).abs() < 0.01, "mean fitted scale {s50}");
    assert!(
        m10_min < 7.0 && m10_max > 13.0,
        "ten tablets: {m10_min} … {m10_max}"
    );
}

#[test]
fn too_few_or_unusable_strengths_give_no_plot() {
    assert_eq!(WeibullFit::of(&[]), None);
    assert_eq!(
        WeibullFit::of(&[2.0, 3.0]),
        None,
        "two points always lie on a line"
    );
    assert_eq!(
        WeibullFit::of(&[2.0, 2.0, 2.0]),
        None,
        "no spread, no slope"
    );
    assert_eq!(WeibullFit::of(&[2.0, 0.0, 3.0]), None);
    assert_eq!(WeibullFit::of(&[2.0, f64::NAN, 3.0]), None);
}

const ROUND: &str = "preset=mcc-typical&shape=cylinder&test=diametral&batch=10&seed=7&m=8";

fn batch_view(q: &str) -> serde_json::Value {
    let s = Session::open(q);
    serde_json::to_value(s.view(&ENGLISH)).unwrap()["outputs"]["batch"].clone()
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn the_page_gets_the_plot_of_the_batch_it_shows() {
    let b = batch_view(ROUND);
    let strengths = numbers(&b["tensile_mpa"]);
    assert_eq!(strengths.len(), 10);
    // Recomputed here from the shown strengths: sorted, Benard's ranks, least squares.
    let mut sorted = strengths.clone();
    sorted.sort_by(f64::total_cmp);
    let x: Vec<f64> = sorted.iter().map(|s| s.ln()).collect();
    let y: Vec<f64> = (1..=10).map(|i| (-(1.0 - rank(i, 10)).ln()).ln()).collect();
    let (xm, ym) = (x.iter().sum::<f64>() / 10.0, y.iter().sum::<f64>() / 10.0);
    let m = x
        .iter()
        .zip(&y)
        .map(|(a, b)| (a - xm) * (b - ym))
        .sum::<f64>()
        / x.iter().map(|a| (a - xm).powi(2)).sum::<f64>();
    let scale = (xm - ym / m).exp();
    assert_eq!(numbers(&b["weibull_ln_strength"]).len(), 10);
    assert_eq!(numbers(&b["weibull_ln_ln"]).len(), 10);
    for (got, want) in numbers(&b["weibull_ln_strength"]).iter().zip(&x) {
        assert!((got - want).abs() < 1e-12);
    }
    for (got, want) in numbers(&b["weibull_ln_ln"]).iter().zip(&y) {
        assert!((got - want).abs() < 1e-12);
    }
    assert!((b["weibull_modulus"].as_f64().unwrap() / m - 1.0).abs() < 1e-10);
    assert!((b["weibull_scale_mpa"].as_f64().unwrap() / scale - 1.0).abs() < 1e-10);
    // Beside what the batch was drawn from: the link's m and ts (mcc-typical's).
    assert_eq!(b["set_modulus"].as_f64(), Some(8.0));
    let (p, _) = tablet_crushing_lab::params::parse_query(ROUND);
    assert_eq!(b["set_scale_mpa"].as_f64(), Some(p.tensile_strength_mpa));
    // The batch CSV says the same fit.
    let csv = Session::open(ROUND).export_batch_csv().unwrap();
    let figure = |key: &str| -> f64 {
        let line = csv
            .lines()
            .find(|l| l.contains(key))
            .unwrap_or_else(|| panic!("{key}: {csv}"));
        line.split(',').nth(2).unwrap().parse().unwrap()
    };
    assert!((figure("weibull_modulus_fit") / m - 1.0).abs() < 1e-6);
    assert!((figure("weibull_scale_fit") / scale - 1.0).abs() < 1e-6);
}

#[test]
fn a_hidden_parameter_takes_its_estimate_along_and_hidden_strengths_the_plot() {
    // An exercise asking for m read off the plot: the points stay, the fitted and set m go.
    let b = batch_view(&format!("{ROUND}&hide=m"));
    assert_eq!(numbers(&b["weibull_ln_ln"]).len(), 10);
    assert!(b["weibull_modulus"].is_null() && b["set_modulus"].is_null());
    assert!(b["weibull_scale_mpa"].as_f64().is_some());
    let csv = Session::open(&format!("{ROUND}&hide=m"))
        .export_batch_csv()
        .unwrap();
    assert!(!csv.contains("weibull_modulus") && csv.contains("weibull_scale_fit"));
    // Hidden strengths (hiding σ_t hides each tablet's, views/hide.rs SAME_NUMBER): no points
    // to plot, hence no fit, and nothing of the scale.
    for hide in ["tensile_stress_mpa", "ts"] {
        let b = batch_view(&format!("{ROUND}&hide={hide}"));
        assert!(numbers(&b["weibull_ln_strength"]).is_empty(), "{hide}");
        assert!(b["weibull_modulus"].is_null() && b["weibull_scale_mpa"].is_null());
        assert!(b["set_scale_mpa"].is_null(), "{hide}");
    }
    // Two tablets are too few for a fit.
    let b = batch_view("preset=mcc-typical&shape=cylinder&test=diametral&batch=2");
    assert!(numbers(&b["weibull_ln_ln"]).is_empty() && b["weibull_modulus"].is_null());
}
