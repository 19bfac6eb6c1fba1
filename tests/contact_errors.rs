//! Bad input: one test per kind; typed errors naming the parameter and range, never NaN.

mod common;
use common::hertz_curve;

use tablet_crushing_lab::contact::{
    preset, ContactError, CylinderLaw, CylinderMaterial, SphereLaw, SphereMaterial, YieldConvention,
};

fn sphere() -> SphereMaterial {
    preset("kostrolith-sphere")
        .unwrap()
        .sphere_material()
        .unwrap()
}
fn cylinder() -> CylinderMaterial {
    preset("lactose-cylinder-4mm")
        .unwrap()
        .cylinder_material()
        .unwrap()
}
fn law() -> SphereLaw {
    SphereLaw::new(sphere(), YieldConvention::default()).unwrap()
}

fn sphere_err(m: SphereMaterial) -> ContactError {
    SphereLaw::new(m, YieldConvention::Continuous).unwrap_err()
}
fn cyl_err(m: CylinderMaterial) -> ContactError {
    CylinderLaw::new(m).unwrap_err()
}

#[test]
fn display_names_parameter_and_range() {
    let e = sphere_err(SphereMaterial {
        radius_mm: -1.0,
        ..sphere()
    });
    assert_eq!(
        e.to_string(),
        "radius_mm = -1 is out of range: allowed > 0 mm"
    );
    let boxed: Box<dyn std::error::Error> = Box::new(e);
    assert!(boxed.to_string().contains("radius_mm"));
}

#[test]
fn non_finite_inputs() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (e, name) in [
            (
                sphere_err(SphereMaterial {
                    radius_mm: bad,
                    ..sphere()
                }),
                "radius_mm",
            ),
            (
                sphere_err(SphereMaterial {
                    youngs_modulus_mpa: bad,
                    ..sphere()
                }),
                "youngs_modulus_mpa",
            ),
            (
                sphere_err(SphereMaterial {
                    poisson_ratio: bad,
                    ..sphere()
                }),
                "poisson_ratio",
            ),
            (
                sphere_err(SphereMaterial {
                    micro_yield_strength_mpa: bad,
                    ..sphere()
                }),
                "micro_yield_strength_mpa",
            ),
            (
                cyl_err(CylinderMaterial {
                    height_mm: bad,
                    ..cylinder()
                }),
                "height_mm",
            ),
            (law().displacement_mm(bad).unwrap_err(), "force_n"),
            (law().force_n(bad).unwrap_err(), "displacement_mm"),
            (law().state(bad).unwrap_err(), "force_n"),
            (law().unloading_from(bad).unwrap_err(), "max_force_n"),
            (
                CylinderLaw::new(cylinder())
                    .unwrap()
                    .stroke_mm(bad)
                    .unwrap_err(),
                "force_n",
            ),
            (
                CylinderLaw::new(cylinder())
                    .unwrap()
                    .force_n(bad)
                    .unwrap_err(),
                "stroke_mm",
            ),
        ] {
            assert_eq!(e.parameter, name);
            assert_eq!(e.allowed, "a finite number");
            assert!(e.to_string().starts_with(name));
        }
    }
}

#[test]
fn radius_not_positive() {
    for r in [0.0, -0.0, -1.0] {
        let e = sphere_err(SphereMaterial {
            radius_mm: r,
            ..sphere()
        });
        assert_eq!((e.parameter, e.allowed), ("radius_mm", "> 0 mm"));
        let e = cyl_err(CylinderMaterial {
            radius_mm: r,
            ..cylinder()
        });
        assert_eq!((e.parameter, e.allowed), ("radius_mm", "> 0 mm"));
    }
}

#[test]
fn youngs_modulus_not_positive() {
    for v in [0.0, -5.0] {
        let e = sphere_err(SphereMaterial {
            youngs_modulus_mpa: v,
            ..sphere()
        });
        assert_eq!((e.parameter, e.allowed), ("youngs_modulus_mpa", "> 0 MPa"));
        let e = cyl_err(CylinderMaterial {
            youngs_modulus_mpa: v,
            ..cylinder()
        });
        assert_eq!((e.parameter, e.allowed), ("youngs_modulus_mpa", "> 0 MPa"));
    }
}

#[test]
fn poisson_ratio_outside_range() {
    for v in [-0.01, 0.5, 0.7] {
        let e = sphere_err(SphereMaterial {
            poisson_ratio: v,
            ..sphere()
        });
        assert_eq!(
            (e.parameter, e.allowed),
            ("poisson_ratio", ">= 0 and < 0.5")
        );
        let e = cyl_err(CylinderMaterial {
            poisson_ratio: v,
            ..cylinder()
        });
        assert_eq!(e.parameter, "poisson_ratio");
    }
    // The ends that are allowed.
    assert!(SphereLaw::new(
        SphereMaterial {
            poisson_ratio: 0.0,
            ..sphere()
        },
        YieldConvention::Paper
    )
    .is_ok());
    assert!(CylinderLaw::new(CylinderMaterial {
        poisson_ratio: 0.4999,
        ..cylinder()
    })
    .is_ok());
}

#[test]
fn yield_strength_not_positive() {
    for v in [0.0, -71.0] {
        let e = sphere_err(SphereMaterial {
            micro_yield_strength_mpa: v,
            ..sphere()
        });
        assert_eq!(
            (e.parameter, e.allowed),
            ("micro_yield_strength_mpa", "> 0 MPa")
        );
    }
}

#[test]
fn height_not_positive() {
    for v in [0.0, -3.0] {
        let e = cyl_err(CylinderMaterial {
            height_mm: v,
            ..cylinder()
        });
        assert_eq!((e.parameter, e.allowed), ("height_mm", "> 0 mm"));
    }
}

#[test]
fn negative_force() {
    let l = law();
    for e in [
        l.displacement_mm(-1.0).unwrap_err(),
        l.state(-1e-300).unwrap_err(),
        CylinderLaw::new(cylinder())
            .unwrap()
            .stroke_mm(-2.0)
            .unwrap_err(),
        CylinderLaw::new(cylinder())
            .unwrap()
            .state(-2.0)
            .unwrap_err(),
    ] {
        assert_eq!((e.parameter, e.allowed), ("force_n", ">= 0 N"));
    }
    let e = l.unloading_from(-1.0).unwrap_err();
    assert_eq!((e.parameter, e.allowed), ("max_force_n", ">= 0 N"));
    // Curves with a bad maximum are empty, not NaN.
    assert!(l.loading_curve(-1.0, 10).is_empty());
    assert!(l.loading_curve(f64::NAN, 10).is_empty());
    assert!(hertz_curve(&l, -1.0, 10).is_empty());
    assert!(CylinderLaw::new(cylinder())
        .unwrap()
        .loading_curve(f64::NAN, 10)
        .is_empty());
}

#[test]
fn negative_displacement() {
    let e = law().force_n(-1e-9).unwrap_err();
    assert_eq!((e.parameter, e.allowed), ("displacement_mm", ">= 0 mm"));
    let e = CylinderLaw::new(cylinder())
        .unwrap()
        .force_n(-0.1)
        .unwrap_err();
    assert_eq!((e.parameter, e.allowed), ("stroke_mm", ">= 0 mm"));
}

#[test]
fn extreme_finite_inputs_error_instead_of_overflow() {
    // s_y/E so large that ω' overflows, or so small that it underflows: rejected, no panic.
    for (e_mpa, sy) in [(1e-300, 1e300), (1e300, 1e-300)] {
        let e = sphere_err(SphereMaterial {
            youngs_modulus_mpa: e_mpa,
            micro_yield_strength_mpa: sy,
            ..sphere()
        });
        assert_eq!(e.parameter, "micro_yield_strength_mpa");
    }
    let e = sphere_err(SphereMaterial {
        youngs_modulus_mpa: f64::MAX,
        ..sphere()
    });
    assert_eq!(e.parameter, "youngs_modulus_mpa");
    // Forces or displacements whose result overflows: a typed error, otherwise finite.
    let l = law();
    for x in [1e300, f64::MAX] {
        match l.displacement_mm(x) {
            Ok(w) => assert!(w.is_finite()),
            Err(e) => assert_eq!(e.parameter, "force_n"),
        }
        match l.force_n(x) {
            Ok(f) => assert!(f.is_finite()),
            Err(e) => assert_eq!(e.parameter, "displacement_mm"),
        }
        match l.unloading_from(x) {
            Ok(u) => assert!(u.energy_absorbed_nmm.is_finite()),
            Err(e) => assert_eq!(e.parameter, "max_force_n"),
        }
        let tiny = CylinderLaw::new(CylinderMaterial {
            youngs_modulus_mpa: 1e-300,
            ..cylinder()
        });
        if let Ok(c) = tiny {
            assert!(c.stroke_mm(x).is_err());
        }
    }
}
