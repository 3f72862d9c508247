//! How much per-vertex time the lighting plan saves: lights the same directional-only batch through the
//! specialised `Infinite` path and through the `General` path that follows the equation line by line, alternating,
//! several runs each, and prints the medians and their ratio.
//!
//! Run: `cargo run --release --example bench_lighting`

use glam::{Vec3, Vec4};
use softgl::pipeline::clip::ClipVertex;
use softgl::pipeline::lighting::{self, LightPlan, Path};
use softgl::pipeline::vertex::Vertex;
use softgl::state::State;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let n = 200_000;
    let verts: Vec<Vertex> = (0..n)
        .map(|i| {
            let t = i as f32 * 0.001;
            let normal = Vec3::new(t.sin(), t.cos(), 0.5 + 0.5 * (t * 0.7).sin());
            Vertex { object: Vec4::new(t.cos(), t.sin(), -3.0, 1.0), color: Vec4::ONE, normal, edge: true }
        })
        .collect();
    println!("lighting {n} vertices, directional lights, infinite viewer, specular on");
    println!("{:>7} {:>14} {:>14} {:>8}", "lights", "infinite ns/v", "general ns/v", "saving");
    for lights in [1usize, 2, 4, 8] {
        let mut s = State::new(1, 1);
        s.lighting.enabled = true;
        s.transform.normalize = true;
        for (i, l) in s.lighting.lights.iter_mut().enumerate().take(lights) {
            l.enabled = true;
            l.diffuse = Vec4::new(0.8, 0.7, 0.6, 1.0);
            l.specular = Vec4::ONE;
            l.position = Vec4::new(i as f32 - 1.5, 1.0, 2.0, 0.0);
        }
        s.lighting.materials[0].specular = Vec4::new(0.5, 0.5, 0.5, 1.0);
        s.lighting.materials[0].shininess = 30.0;
        let fast = LightPlan::build(&s).expect("lighting is on");
        assert_eq!(fast.path, Path::Infinite);
        let general = LightPlan { path: Path::General, ..fast.clone() };
        let mut out = vec![ClipVertex::<4>::default(); n];
        let (mut tf, mut tg) = (Vec::new(), Vec::new());
        for _ in 0..9 {
            for (plan, times) in [(&fast, &mut tf), (&general, &mut tg)] {
                let t = Instant::now();
                lighting::run(plan, &verts, &[], &s.lighting.materials, &[], false, &mut out);
                times.push(t.elapsed().as_secs_f64() * 1e9 / n as f64);
                std::hint::black_box(&out);
            }
        }
        let (f, g) = (median(tf), median(tg));
        println!("{lights:>7} {f:>14.1} {g:>14.1} {:>7.0}%", 100.0 * (1.0 - f / g));
    }
}
