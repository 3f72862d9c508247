//! Rasterization (GL 1.5 §3.3-3.5): walks the pixels of a set-up primitive tile by tile and hands each covered
//! pixel to the fragment stage.
//!
//! The screen is divided into 64×64 tiles, as in llvmpipe; a primitive visits the tiles its bounding box touches,
//! and a tile that lies wholly outside one edge is skipped. Each pixel's coverage is decided by exact integer edge
//! functions, so the result does not depend on the order in which tiles are visited.

use super::fragment;
use super::setup::{Edge, Setup};
use crate::framebuffer::Framebuffer;
use crate::plan::Plan;

/// Tile edge length in pixels.
pub const TILE: i32 = 64;

#[inline]
fn eval(e: &Edge, i: i32, j: i32) -> i64 {
    e.dx * i as i64 + e.dy * j as i64 + e.c
}

/// Whether the tile [x0, x1) × [y0, y1) lies wholly outside edge `e` (its best corner is outside).
fn tile_outside(e: &Edge, x0: i32, y0: i32, x1: i32, y1: i32) -> bool {
    let i = if e.dx > 0 { x1 - 1 } else { x0 };
    let j = if e.dy > 0 { y1 - 1 } else { y0 };
    eval(e, i, j) <= 0
}

/// Visits every covered pixel of `s`, tile by tile.
pub fn fill(plan: &Plan, fb: &mut Framebuffer, s: &Setup) {
    let edges = &s.edges[..s.n_edges];
    let [bx0, by0, bx1, by1] = s.bbox;
    let mut ty = by0 - by0.rem_euclid(TILE);
    while ty < by1 {
        let mut tx = bx0 - bx0.rem_euclid(TILE);
        while tx < bx1 {
            let (x0, y0) = (tx.max(bx0), ty.max(by0));
            let (x1, y1) = ((tx + TILE).min(bx1), (ty + TILE).min(by1));
            if !edges.iter().any(|e| tile_outside(e, x0, y0, x1, y1)) {
                fill_tile(plan, fb, s, edges, [x0, y0, x1, y1]);
            }
            tx += TILE;
        }
        ty += TILE;
    }
}

/// The pixels [lo, hi) of row `j` inside all `edges`, within [x0, x1).
#[inline]
fn row_span(edges: &[Edge], j: i32, x0: i32, x1: i32) -> (i32, i32) {
    let (mut lo, mut hi) = (x0 as i64, x1 as i64);
    for e in edges {
        // E(i) = dx·i + b > 0.
        let b = e.dy * j as i64 + e.c;
        match e.dx.signum() {
            1 => lo = lo.max((-b).div_euclid(e.dx) + 1),
            -1 => hi = hi.min(-((-b).div_euclid(-e.dx))),
            _ if b <= 0 => return (0, 0),
            _ => {}
        }
    }
    if lo >= hi { (0, 0) } else { (lo as i32, hi as i32) }
}

fn fill_tile(plan: &Plan, fb: &mut Framebuffer, s: &Setup, edges: &[Edge], r: [i32; 4]) {
    for j in r[1]..r[3] {
        let (lo, hi) = row_span(edges, j, r[0], r[2]);
        if lo < hi {
            fragment::span(plan, fb, s, j, lo, hi);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The span solver agrees with testing every pixel.
    #[test]
    fn spans_match_per_pixel_tests() {
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 33) as i64 % 2001) - 1000
        };
        for _ in 0..2000 {
            let edges: Vec<Edge> = (0..3).map(|_| Edge { dx: next(), dy: next(), c: next() * 50 }).collect();
            for j in -5..5 {
                let (lo, hi) = row_span(&edges, j, -20, 20);
                for i in -20..20 {
                    let inside = edges.iter().all(|e| eval(e, i, j) > 0);
                    assert_eq!(inside, i >= lo && i < hi, "edges {edges:?} row {j} pixel {i}");
                }
            }
        }
    }
}
