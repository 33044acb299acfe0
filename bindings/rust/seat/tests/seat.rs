//! The Rust wrapper on the built-in manikin and a fixture body: the seat, its
//! arrays, every error path with the library's message, progress, and
//! cancellation from another thread. The same cases as bindings/python and
//! bindings/csharp (docs/bindings.md, "What each wrapper's tests cover").
mod support;

use seat::sys;
use seat::{Array, Context, GenerateParams, ImportanceParams, ManikinParams};
use std::ops::ControlFlow;
use std::sync::mpsc;
use support::BodyArrays;

fn manikin(ctx: &mut Context, pose: i32) -> seat::Body {
    let mut p = ManikinParams::default();
    p.pose = pose;
    ctx.manikin(&p).unwrap()
}

/// What holds for every seat: sizes agree with the grid, indices stay in
/// range, faces outside the grid count on from its vertices.
fn check_seat(seat: &seat::Seat) -> sys::seat_metrics_t {
    let (rows, cols) = seat.grid_dims().unwrap();
    let (vertices, quads) = (seat.vertices().unwrap(), seat.quads().unwrap());
    assert_eq!(vertices.len() as u32, (rows + 1) * (cols + 1));
    assert_eq!(quads.len() as u32, rows * cols);
    assert_eq!(seat.faces().unwrap().len(), quads.len());
    assert!(quads.iter().flatten().all(|&i| (i as usize) < vertices.len()));
    assert!(vertices.iter().flatten().all(|x| x.is_finite()));
    let (extra_v, extra_q) = (seat.extra_vertices().unwrap(), seat.extra_quads().unwrap());
    let extra_f = seat.extra_faces().unwrap();
    assert_eq!(extra_q.len(), extra_f.len());
    assert!(extra_q.iter().flatten().all(|&i| (i as usize) < vertices.len() + extra_v.len()));
    assert!(extra_f.iter().all(|f| f.column == -1));
    seat.metrics().unwrap()
}

#[test]
fn manikin_seat() {
    let mut ctx = Context::new().unwrap();
    let body = manikin(&mut ctx, sys::SEAT_POSE_UPRIGHT);
    let seat = ctx.generate(&body, None, &GenerateParams::default()).unwrap();
    let m = check_seat(&seat);
    // 3 x 7 with border and ground rings, refined once as the weighted
    // fitting's control mesh
    assert_eq!(m.surface_status, sys::SEAT_SURFACE_FITTED);
    assert_eq!(seat.grid_dims().unwrap(), (22, 14));
    assert_eq!((m.rows, m.validity, m.penetrating_vertices), (7, 0, 0));
    assert_eq!(m.optimize_status, sys::SEAT_OPTIMIZE_APPLIED);
    assert!(m.supported_weight_share > 0.5 && m.supported_weight_share < 0.95);
    assert!(m.contact_peak_pressure_pa > 1000.0 && m.contact_peak_pressure_pa < 50000.0);
    let kinds: Vec<i32> = seat.faces().unwrap().iter().map(|f| f.kind).collect();
    for kind in [sys::SEAT_FACE_SUPPORT, sys::SEAT_FACE_BORDER, sys::SEAT_FACE_GROUND] {
        assert!(kinds.contains(&kind));
    }
    assert!(!seat.planes().unwrap().is_empty());
    assert!(seat.extra_quads().unwrap().is_empty()); // the advanced model has none
    let again = ctx.generate(&body, None, &GenerateParams::default()).unwrap();
    assert_eq!(again.vertices().unwrap(), seat.vertices().unwrap()); // deterministic
    let mut reused = vec![[0.0; 3]; 23 * 15];
    assert_eq!(again.vertices_into(&mut reused).unwrap(), 23 * 15);
    assert_eq!(reused, seat.vertices().unwrap());
    let err = again.vertices_into(&mut reused[..10]).unwrap_err();
    assert_eq!(err.status(), sys::SEAT_ERR_BUFFER_TOO_SMALL);
}

#[test]
fn initial_model_has_armrests_outside_the_grid() {
    let mut ctx = Context::new().unwrap();
    let body = manikin(&mut ctx, sys::SEAT_POSE_FOREARMS_ON_ARMRESTS);
    let mut p = GenerateParams::default();
    p.model = sys::SEAT_MODEL_INITIAL;
    let seat = ctx.generate(&body, None, &p).unwrap();
    check_seat(&seat);
    let kinds: Vec<i32> = seat.extra_faces().unwrap().iter().map(|f| f.kind).collect();
    assert_eq!(kinds.iter().filter(|&&k| k == sys::SEAT_FACE_ARMREST).count(), 2);
    assert_eq!(kinds.iter().filter(|&&k| k == sys::SEAT_FACE_CONNECTOR).count(), 2);
}

#[test]
fn body_from_borrowed_arrays_round_trips() {
    let mut ctx = Context::new().unwrap();
    let m = manikin(&mut ctx, sys::SEAT_POSE_UPRIGHT);
    let arrays = BodyArrays::of(&m);
    // positions as columns 1..4 of a wider table: read in place through a stride
    let wide: Vec<f64> =
        arrays.positions.iter().flat_map(|p| [9.0, p[0], p[1], p[2], 9.0]).collect();
    let mut desc = arrays.desc();
    desc.positions = Array::strided(&wide[1..], arrays.positions.len(), 3, 5).unwrap();
    desc.mass_kg = 75.0;
    let body = ctx.body(&desc).unwrap();
    assert_eq!(body.positions().unwrap(), arrays.positions);
    assert_eq!(body.triangles().unwrap(), arrays.triangles);
    assert_eq!(body.stats().unwrap().vertex_count, m.stats().unwrap().vertex_count);
    assert!(Array::strided(&wide[1..], arrays.positions.len(), 3, 6).is_none());
}

#[test]
fn pose_moves_the_rest_body() {
    // identity rotations and a root translation move every vertex by it
    let mut ctx = Context::new().unwrap();
    let rest = manikin(&mut ctx, sys::SEAT_POSE_UPRIGHT);
    let rotations = vec![[0.0, 0.0, 0.0, 1.0f64]; rest.joints().unwrap().len()];
    let posed = ctx
        .pose(&rest, Array::rows(&rotations), sys::SEAT_ROTATION_LOCAL, [0.1, 0.0, 0.0])
        .unwrap();
    for (p, r) in posed.positions().unwrap().iter().zip(rest.positions().unwrap()) {
        let moved = [p[0] - r[0] - 0.1, p[1] - r[1], p[2] - r[2]];
        assert!(moved.iter().all(|d| d.abs() < 1e-12), "{moved:?}");
    }
}

#[test]
fn importance_map() {
    let mut ctx = Context::new().unwrap();
    let body = manikin(&mut ctx, sys::SEAT_POSE_UPRIGHT);
    let map = ctx.importance(&body, &ImportanceParams::default()).unwrap();
    let s = map.summary().unwrap();
    let pressure = map.pressure().unwrap();
    assert_eq!(pressure.len() as u64, body.stats().unwrap().vertex_count);
    assert_eq!(s.peak_pressure_pa, pressure.iter().cloned().fold(0.0, f64::max));
    let vertical: f64 = s.vertical_load_per_role_n.iter().sum();
    assert!((vertical - s.body_weight_n).abs() < 1e-6 * s.body_weight_n);
    let with_map = ctx.generate(&body, Some(&map), &GenerateParams::default()).unwrap();
    let without = ctx.generate(&body, None, &GenerateParams::default()).unwrap();
    assert_eq!(
        with_map.metrics().unwrap().supported_weight_share,
        without.metrics().unwrap().supported_weight_share
    );
}

#[test]
fn progress_reports_every_stage_in_order() {
    let mut ctx = Context::new().unwrap();
    let body = manikin(&mut ctx, sys::SEAT_POSE_UPRIGHT);
    let mut seen = Vec::new();
    ctx.generate_with_progress(&body, None, &GenerateParams::default(), |stage, fraction| {
        seen.push((stage, fraction));
        ControlFlow::Continue(())
    })
    .unwrap();
    // the order they run in: the weighted fitting (4) before the metrics (3)
    let order = [0, 1, 2, 4, 3];
    let stages: Vec<i32> = seen.iter().map(|s| order[s.0 as usize]).collect();
    assert!(stages.windows(2).all(|w| w[0] <= w[1]));
    for stage in 0..=sys::SEAT_STAGE_WEIGHTED_FIT {
        let f: Vec<f64> = seen.iter().filter(|s| s.0 == stage).map(|s| s.1).collect();
        assert!(f.windows(2).all(|w| w[0] <= w[1]), "stage {stage}");
        assert_eq!((f[0], *f.last().unwrap()), (0.0, 1.0), "stage {stage}");
    }
}

fn fixture_stem() -> Option<std::path::PathBuf> {
    match support::fixtures_dir() {
        Some(dir) => Some(dir.join("male_75_17_f0")),
        None => {
            eprintln!("skipped: no fixture bodies (../shared/data/fixtures or $SEAT_FIXTURES)");
            None
        }
    }
}

#[test]
fn fixture_body() {
    let stem = match fixture_stem() {
        Some(stem) => stem,
        None => return,
    };
    let fixture = support::read_fixture(&stem);
    let mut ctx = Context::new().unwrap();
    let body = ctx.body(&fixture.arrays.desc()).unwrap();
    let s = body.stats().unwrap();
    assert_eq!((s.vertex_count, s.triangle_count), (fixture.vertex_count, fixture.triangle_count));
    assert_eq!(s.vertex_count, 13380);
    assert!((s.volume - fixture.volume_m3).abs() < 1e-6); // 6 decimals in the JSON
    let m = check_seat(&ctx.generate(&body, None, &GenerateParams::default()).unwrap());
    assert_eq!(m.validity, 0);
    assert!(m.supported_weight_share > 0.3 && m.supported_weight_share < 0.95);
}

#[test]
fn fixture_seat_equals_the_command_line_tools() {
    let stem = match fixture_stem() {
        Some(stem) => stem,
        None => return,
    };
    let cli = std::env::var_os("SEAT_CLI")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| support::repo().join("build/apps/seat/seat"));
    if !cli.exists() {
        eprintln!("skipped: no command-line tool (build/apps/seat/seat or $SEAT_CLI)");
        return;
    }
    let out = std::process::Command::new(cli)
        .arg("generate")
        .arg(&stem)
        .args(["-o", "", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let theirs = support::json::parse(&String::from_utf8(out.stdout).unwrap());
    let theirs = theirs.get("metrics");
    let mut ctx = Context::new().unwrap();
    let body = ctx.body(&support::read_fixture(&stem).arrays.desc()).unwrap();
    let ours = ctx.generate(&body, None, &GenerateParams::default()).unwrap().metrics().unwrap();
    assert_eq!(ours.supported_weight_share, theirs.get("supported_weight_share").num());
    assert_eq!(ours.total_support, theirs.get("total_support").num());
    assert_eq!(ours.supported_vertices as f64, theirs.get("supported_vertices").num());
    assert_eq!(ours.contact_load_n, theirs.get("contact_load_n").num());
}

type Change = fn(&mut BodyArrays);

/// (label, what to change in the manikin's arrays, status, a piece of the message)
const BODY_ERRORS: &[(&str, Change, i32, &str)] = &[
    (
        "not finite",
        |a| a.positions[5][1] = f64::NAN,
        sys::SEAT_ERR_NOT_FINITE,
        "positions[5] is not finite",
    ),
    (
        "zero normal",
        |a| {
            let mut n = vec![[1.0; 3]; a.positions.len()];
            n[7] = [0.0; 3];
            a.normals = Some(n);
        },
        sys::SEAT_ERR_ZERO_NORMAL,
        "normals[7] has zero length",
    ),
    (
        "index",
        |a| a.triangles[3][2] = a.positions.len() as u32,
        sys::SEAT_ERR_INDEX_OUT_OF_RANGE,
        "triangles[3][2]",
    ),
    (
        "negative weight",
        |a| a.weights[4][0] = -0.5,
        sys::SEAT_ERR_NEGATIVE_WEIGHT,
        "skin_weights[4][0] = -0.5 is negative",
    ),
    (
        "zero weight sum",
        |a| a.weights[4] = [0.0; 4],
        sys::SEAT_ERR_ZERO_WEIGHT_SUM,
        "skin_weights[4] sums to zero",
    ),
    ("bad parent", |a| a.parents[3] = 99, sys::SEAT_ERR_BAD_PARENT, "joint_parents[3] = 99"),
    ("cycle", |a| a.parents[0] = 2, sys::SEAT_ERR_SKELETON_CYCLE, "is on a cycle"),
    ("bad role", |a| a.roles[2] = 77, sys::SEAT_ERR_BAD_ROLE, "joint_roles[2] = 77"),
    (
        "missing role",
        |a| a.roles[0] = sys::SEAT_ROLE_OTHER,
        sys::SEAT_ERR_MISSING_ROLE,
        "required role pelvis",
    ),
    ("scale", |a| a.units_per_metre = 0.001, sys::SEAT_ERR_BODY_SCALE, "set units_per_metre = 1"),
    (
        "rotated",
        |a| a.forward_axis = sys::SEAT_AXIS_POS_X,
        sys::SEAT_ERR_ROTATED,
        "the body looks rotated",
    ),
    (
        "inverted",
        |a| a.triangles.iter_mut().for_each(|t| t.reverse()),
        sys::SEAT_ERR_INVERTED_MESH,
        "wound clockwise",
    ),
    (
        "count",
        |a| {
            a.weights.pop();
            a.weight_joints.pop();
        },
        sys::SEAT_ERR_BAD_COUNT,
        "must equal positions.count",
    ),
    (
        "argument",
        |a| a.up_axis = 9,
        sys::SEAT_ERR_INVALID_ARGUMENT,
        "up_axis 9 is not a SEAT_AXIS_* value",
    ),
];

#[test]
fn body_errors() {
    let mut ctx = Context::new().unwrap();
    let m = manikin(&mut ctx, sys::SEAT_POSE_UPRIGHT);
    let good = BodyArrays::of(&m);
    for (label, change, status, message) in BODY_ERRORS {
        let mut a = good.clone();
        change(&mut a);
        let err = ctx.body(&a.desc()).err().unwrap_or_else(|| panic!("{label}: accepted"));
        assert_eq!(err.status(), *status, "{label}: {err}");
        assert_eq!(err.status_name(), seat::status_name(*status));
        assert!(err.message().contains(message), "{label}: {err}");
        assert!(err.to_string().contains(message) && err.to_string().starts_with("SEAT_ERR_"));
        assert_eq!(ctx.last_error(), err.message());
    }
    // rows of the wrong width: the library names the array
    let mut desc = good.desc();
    let two: Vec<[u32; 2]> = good.triangles.iter().map(|t| [t[0], t[1]]).collect();
    desc.triangles = Array::rows(&two);
    let err = ctx.body(&desc).err().unwrap();
    assert_eq!(err.status(), sys::SEAT_ERR_BAD_ARRAY_TYPE);
    assert!(err.message().contains("triangles.components is 2"), "{err}");
}

#[test]
fn call_errors() {
    let mut ctx = Context::new().unwrap();
    let body = manikin(&mut ctx, sys::SEAT_POSE_UPRIGHT);
    let mut tall = ManikinParams::default();
    tall.stature_m = 3.0;
    let err = ctx.manikin(&tall).err().unwrap();
    assert_eq!(err.status(), sys::SEAT_ERR_OUT_OF_RANGE);
    assert!(err.message().contains("stature_m 3 is outside"), "{err}");

    let standing = manikin(&mut ctx, sys::SEAT_POSE_STANDING);
    let err = ctx.generate(&standing, None, &GenerateParams::default()).err().unwrap();
    assert_eq!(err.status(), sys::SEAT_ERR_UNSUPPORTED_POSE);
    assert!(err.message().contains("no seat contact"), "{err}");

    let mut flags = GenerateParams::default();
    flags.flags = 1 << 20;
    let err = ctx.generate(&body, None, &flags).err().unwrap();
    assert_eq!(err.status(), sys::SEAT_ERR_INVALID_ARGUMENT);
    assert!(err.message().contains("flags 0x100000"), "{err}");

    let mut none = ImportanceParams::default();
    none.supported_roles = sys::SEAT_ROLES_NONE;
    let err = ctx.importance(&body, &none).err().unwrap();
    assert_eq!(err.status(), sys::SEAT_ERR_UNSUPPORTABLE);
    assert!(err.message().contains("no vertex may be supported"), "{err}");

    let mut short = ImportanceParams::default();
    short.max_iterations = 1;
    let err = ctx.importance(&body, &short).err().unwrap();
    assert_eq!(err.status(), sys::SEAT_ERR_NO_CONVERGENCE);
    assert!(err.message().contains("reached max_iterations (1)"), "{err}");

    let err = ctx
        .generate_with_progress(&body, None, &GenerateParams::default(), |_, _| {
            ControlFlow::Break(())
        })
        .err()
        .unwrap();
    assert!(err.is_cancelled());
    assert!(err.message().contains("cancelled by the progress callback"), "{err}");

    let rotations = vec![[0.0f64; 4]; 3];
    let err =
        ctx.pose(&body, Array::rows(&rotations), sys::SEAT_ROTATION_LOCAL, [0.0; 3]).err().unwrap();
    assert_eq!(err.status(), sys::SEAT_ERR_BAD_COUNT);
    assert!(err.message().contains("rotations"), "{err}");
}

#[test]
fn every_status_has_its_name() {
    let codes: Vec<(&str, sys::Value)> =
        sys::CONSTANTS.iter().filter(|(n, _)| n.starts_with("SEAT_ERR_")).cloned().collect();
    assert_eq!(codes.len(), 27);
    for (name, code) in codes {
        let code = match code {
            sys::Value::Integer(code) => code,
            sys::Value::Double(_) => panic!("{name} is not an integer"),
        };
        assert_eq!(seat::Error::new(code as i32, "m").status_name(), name);
    }
    assert_eq!(seat::Error::new(999, "m").status_name(), "SEAT_ERR_UNKNOWN");
    assert_eq!(seat::Error::new(999, "").to_string(), "SEAT_ERR_UNKNOWN");
}

#[test]
fn a_panic_in_the_callback_is_resumed_after_the_call() {
    let mut ctx = Context::new().unwrap();
    let body = manikin(&mut ctx, sys::SEAT_POSE_UPRIGHT);
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let _ = ctx.generate_with_progress(&body, None, &GenerateParams::default(), |_, _| {
            panic!("from the callback")
        });
    }));
    let payload = caught.err().unwrap();
    assert_eq!(payload.downcast_ref::<&str>(), Some(&"from the callback"));
    let seat = ctx.generate(&body, None, &GenerateParams::default()).unwrap();
    assert_eq!(seat.metrics().unwrap().rows, 7); // the context still works
}

#[test]
fn cancel_from_another_thread() {
    let mut ctx = Context::new().unwrap();
    let body = manikin(&mut ctx, sys::SEAT_POSE_UPRIGHT);
    let canceller = ctx.canceller();
    let (started_tx, started_rx) = mpsc::channel();
    let (sent_tx, sent_rx) = mpsc::channel();
    let result = std::thread::scope(|s| {
        s.spawn(move || {
            // the other thread cancels while the optimisation runs; the
            // callback waits until it has, so nothing depends on timing
            started_rx.recv().unwrap();
            canceller.cancel().unwrap();
            sent_tx.send(()).unwrap();
        });
        let mut started = false;
        ctx.generate_with_progress(&body, None, &GenerateParams::default(), |stage, _| {
            if stage == sys::SEAT_STAGE_OPTIMIZE && !started {
                started = true;
                started_tx.send(()).unwrap();
                sent_rx.recv().unwrap();
            }
            ControlFlow::Continue(())
        })
    });
    let err = result.err().expect("the call was cancelled");
    assert!(err.is_cancelled() && err.message().contains("cancel"), "{err}");
    // the request does not outlive its call
    assert_eq!(
        ctx.generate(&body, None, &GenerateParams::default()).unwrap().metrics().unwrap().rows,
        7
    );
}

#[test]
fn readme_example_runs() {
    // cargo test builds the examples beside the test executables' folder
    let exe = std::env::current_exe().unwrap();
    let example = exe.parent().unwrap().parent().unwrap().join("examples/readme");
    let out = std::process::Command::new(&example)
        .output()
        .unwrap_or_else(|e| panic!("{}: {e}", example.display()));
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let share: f64 = text
        .strip_prefix("supported share of body weight: ")
        .and_then(|t| t.strip_suffix(" %\n"))
        .unwrap_or_else(|| panic!("{text:?}"))
        .parse()
        .unwrap();
    let mut ctx = Context::new().unwrap();
    let body = manikin(&mut ctx, sys::SEAT_POSE_UPRIGHT);
    let m = ctx.generate(&body, None, &GenerateParams::default()).unwrap().metrics().unwrap();
    assert_eq!(format!("{:.1}", share), format!("{:.1}", 100.0 * m.supported_weight_share));
}
