//! Test helpers: the fixture bodies of ../shared (data README section 7) and
//! the manikin's arrays, owned, to build bodies from.
#![allow(dead_code)]
pub mod json;

use seat::sys;
use std::path::PathBuf;

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../..")
}

/// ../shared/data/fixtures beside the repository, or $SEAT_FIXTURES; None
/// when absent (the unit tests pass on the manikin alone).
pub fn fixtures_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("SEAT_FIXTURES")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo().join("../shared/data/fixtures"));
    dir.is_dir().then(|| dir)
}

/// A body's arrays, owned: read from a fixture or copied out of a body.
#[derive(Clone)]
pub struct BodyArrays {
    pub positions: Vec<[f64; 3]>,
    pub normals: Option<Vec<[f64; 3]>>,
    pub triangles: Vec<[u32; 3]>,
    pub weights: Vec<[f32; 4]>,
    pub weight_joints: Vec<[i32; 4]>,
    pub parents: Vec<i32>,
    pub roles: Vec<i32>,
    pub heads: Vec<[f64; 3]>,
    pub tails: Vec<[f64; 3]>,
    pub units_per_metre: f64,
    pub up_axis: i32,
    pub forward_axis: i32,
    pub mass_kg: f64,
}

impl BodyArrays {
    pub fn desc(&self) -> seat::BodyDesc<'_> {
        seat::BodyDesc {
            positions: seat::Array::rows(&self.positions),
            normals: self.normals.as_ref().map(|n| seat::Array::rows(n)),
            triangles: seat::Array::rows(&self.triangles),
            skin_weights: seat::Array::rows(&self.weights),
            skin_joints: Some(seat::Array::rows(&self.weight_joints)),
            joint_parents: seat::Array::column(&self.parents),
            joint_roles: seat::Array::column(&self.roles),
            joint_heads: seat::Array::rows(&self.heads),
            joint_tails: seat::Array::rows(&self.tails),
            units_per_metre: self.units_per_metre,
            up_axis: self.up_axis,
            forward_axis: self.forward_axis,
            mass_kg: self.mass_kg,
        }
    }

    /// The arrays of a body, four influences a vertex.
    pub fn of(body: &seat::Body) -> BodyArrays {
        let (joints, weights) = body.influences(4).unwrap();
        let skeleton = body.joints().unwrap();
        BodyArrays {
            positions: body.positions().unwrap(),
            normals: None,
            triangles: body.triangles().unwrap(),
            weights: weights
                .chunks(4)
                .map(|w| [w[0] as f32, w[1] as f32, w[2] as f32, w[3] as f32])
                .collect(),
            weight_joints: joints.chunks(4).map(|j| [j[0], j[1], j[2], j[3]]).collect(),
            parents: skeleton.iter().map(|j| j.parent).collect(),
            roles: skeleton.iter().map(|j| j.role).collect(),
            heads: skeleton.iter().map(|j| j.head).collect(),
            tails: skeleton.iter().map(|j| j.tail).collect(),
            units_per_metre: 0.0,
            up_axis: 0,
            forward_axis: 0,
            mass_kg: 0.0,
        }
    }
}

pub struct Fixture {
    pub arrays: BodyArrays,
    pub vertex_count: u64,
    pub triangle_count: u64,
    pub volume_m3: f64,
}

fn floats3(rest: &str) -> [f64; 3] {
    let v: Vec<f64> = rest.split_whitespace().map(|x| x.parse().unwrap()).collect();
    [v[0], v[1], v[2]]
}

/// Reads NAME.obj (v, vn, f a//a, 1-based) and NAME.skel.json. Weights are
/// read as f32, as the command-line tool reads them.
pub fn read_fixture(stem: &std::path::Path) -> Fixture {
    let obj = std::fs::read_to_string(stem.with_extension("obj")).unwrap();
    let (mut positions, mut normals, mut triangles) = (Vec::new(), Vec::new(), Vec::new());
    for line in obj.lines() {
        let (kind, rest) = line.split_once(' ').unwrap_or((line, ""));
        match kind {
            "v" => positions.push(floats3(rest)),
            "vn" => normals.push(floats3(rest)),
            "f" => {
                let c: Vec<u32> = rest
                    .split_whitespace()
                    .map(|c| c.split('/').next().unwrap().parse::<u32>().unwrap() - 1)
                    .collect();
                triangles.push([c[0], c[1], c[2]]);
            }
            _ => {}
        }
    }
    let text = std::fs::read_to_string(stem.with_extension("skel.json")).unwrap();
    let skel = json::parse(&text);
    let role_of = |name: &str| {
        (0..sys::SEAT_ROLE_COUNT)
            .find(|&r| seat::role_name(r) == Some(name))
            .unwrap_or_else(|| panic!("unknown role {name}"))
    };
    let joints = skel.get("joints").items();
    let xyz = |v: &json::Json| [v.items()[0].num(), v.items()[1].num(), v.items()[2].num()];
    let w = skel.get("weights");
    let mut weights = vec![[0f32; 4]; positions.len()];
    let mut weight_joints = vec![[-1i32; 4]; positions.len()];
    for (v, (js, ws)) in
        w.get("joint_indices").items().iter().zip(w.get("joint_weights").items()).enumerate()
    {
        for (k, (j, x)) in js.items().iter().zip(ws.items()).enumerate() {
            weight_joints[v][k] = j.num() as i32;
            weights[v][k] = x.num() as f32;
        }
    }
    Fixture {
        arrays: BodyArrays {
            positions,
            normals: Some(normals),
            triangles,
            weights,
            weight_joints,
            parents: joints.iter().map(|j| j.get("parent").num() as i32).collect(),
            roles: joints.iter().map(|j| role_of(j.get("role").str())).collect(),
            heads: joints.iter().map(|j| xyz(j.get("head"))).collect(),
            tails: joints.iter().map(|j| xyz(j.get("tail"))).collect(),
            units_per_metre: 0.0,
            up_axis: 0,
            forward_axis: 0,
            mass_kg: 0.0,
        },
        vertex_count: skel.get("vertex_count").num() as u64,
        triangle_count: skel.get("triangle_count").num() as u64,
        volume_m3: skel.get("volume_m3").num(),
    }
}
