//! Vertex arrays through the safe API: a draw from arrays gives the pixels of the same vertices sent one by one
//! with glColor / glNormal / glVertex (GL 1.5 §2.8 defines the array commands by them), whether from client
//! memory or buffer objects, with glDrawArrays or glDrawElements (whose vertex cache transforms each vertex once,
//! whatever the index order), for random meshes, strides, index types and lighting; and hostile pointers, strides
//! and counts draw nothing and never panic.

use glam::{DVec4, Vec3, Vec4};
use softgl::context::arrays::{NoClientMemory, SliceMemory};
use softgl::enums::*;
use softgl::state::arrays::ArrayKind;
use softgl::{ClearMask, Context, ContextConfig, Precision, Primitive};

mod support;

use support::Rng;

const W: usize = 48;
const H: usize = 40;

/// A mesh: per-vertex position, colour and normal, and the indices of a draw.
struct Mesh {
    pos: Vec<[f32; 3]>,
    col: Vec<[f32; 4]>,
    nrm: Vec<[f32; 3]>,
    idx: Vec<u32>,
}

fn mesh(r: &mut Rng, verts: usize, refs: usize) -> Mesh {
    let pos = (0..verts).map(|_| [r.f() * 0.95, r.f() * 0.95, r.f() * 0.5]).collect();
    let col = (0..verts).map(|_| [r.f().abs(), r.f().abs(), r.f().abs(), 1.0]).collect();
    let nrm = (0..verts).map(|_| [r.f(), r.f(), 1.0]).collect();
    let idx = (0..refs).map(|_| (r.next() % verts as u64) as u32).collect();
    Mesh { pos, col, nrm, idx }
}

fn context(precision: Precision, lit: bool, color_material: bool) -> Context {
    support::lit_context(W, H, precision, lit.then_some(Vec4::new(0.3, 0.5, 1.0, 1.0)), color_material)
}

/// The mesh interleaved as the arrays will read it: each vertex `stride` bytes, position at 0 (3 floats), colour
/// at 12 (4 floats), normal at 28 (3 floats), the rest padding.
fn interleave(m: &Mesh, stride: usize) -> Vec<u8> {
    let mut out = vec![0u8; m.pos.len() * stride];
    for (i, v) in out.chunks_exact_mut(stride).enumerate() {
        let fs: Vec<f32> = m.pos[i].iter().chain(&m.col[i]).chain(&m.nrm[i]).copied().collect();
        for (k, f) in fs.iter().enumerate() {
            v[4 * k..4 * k + 4].copy_from_slice(&f.to_ne_bytes());
        }
    }
    out
}

fn set_pointers(c: &mut Context, stride: i32, base: usize) {
    c.array_pointer(ArrayKind::Vertex, 3, GL_FLOAT, stride, base).unwrap();
    c.array_pointer(ArrayKind::Color, 4, GL_FLOAT, stride, base + 12).unwrap();
    c.array_pointer(ArrayKind::Normal, 3, GL_FLOAT, stride, base + 28).unwrap();
    for a in [GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY] {
        c.enable_client_state(a, true).unwrap();
    }
}

fn index_bytes(idx: &[u32], ty: u32) -> Vec<u8> {
    match ty {
        GL_UNSIGNED_BYTE => idx.iter().map(|&i| i as u8).collect(),
        GL_UNSIGNED_SHORT => idx.iter().flat_map(|&i| (i as u16).to_ne_bytes()).collect(),
        _ => idx.iter().flat_map(|&i| i.to_ne_bytes()).collect(),
    }
}

#[test]
fn array_draws_equal_immediate_vertices() {
    let mut r = Rng(11);
    // Quads are left out: Mesa splits an indexed draw's quads along the other diagonal (c_tests/arrays_elements.c).
    let modes = [
        Primitive::Points,
        Primitive::Lines,
        Primitive::LineStrip,
        Primitive::LineLoop,
        Primitive::Triangles,
        Primitive::TriangleStrip,
        Primitive::TriangleFan,
        Primitive::QuadStrip,
        Primitive::Polygon,
    ];
    for case in 0..36usize {
        let mode = modes[case % modes.len()];
        let precision = if case % 6 == 5 { Precision::Double } else { Precision::Single };
        let (lit, cm) = (case % 2 == 0, case % 3 == 0);
        let verts = if case % 4 == 0 { 200 } else { 3 + (r.next() % 60) as usize };
        // Some draws longer than a batch, so that the index chunks are cut where glBegin's batches are.
        let refs = if case % 9 == 0 { 7000 } else { 3 + (r.next() % 90) as usize };
        let m = mesh(&mut r, verts, refs);
        let stride = 40 + 4 * (r.next() % 3) as usize;
        let data = interleave(&m, stride);
        let ty = if verts <= 256 && case % 3 == 0 {
            GL_UNSIGNED_BYTE
        } else if case % 3 == 1 {
            GL_UNSIGNED_SHORT
        } else {
            GL_UNSIGNED_INT
        };

        // The reference: the same vertices one by one.
        let mut a = context(precision, lit, cm);
        a.begin(mode).unwrap();
        for &i in &m.idx {
            let i = i as usize;
            a.color(Vec4::from_array(m.col[i]));
            a.normal(Vec3::from_array(m.nrm[i]));
            a.vertex(DVec4::new(m.pos[i][0] as f64, m.pos[i][1] as f64, m.pos[i][2] as f64, 1.0));
        }
        a.end().unwrap();
        let reference = a.framebuffer().color.clone();
        assert!(reference.iter().any(|p| p[..3] != [0, 0, 0]), "case {case}: something is drawn");

        // glDrawElements from client memory: the vertices, then the indices after them.
        let mut b = context(precision, lit, cm);
        let mut mem = data.clone();
        let at = mem.len();
        mem.extend(index_bytes(&m.idx, ty));
        set_pointers(&mut b, stride as i32, 0);
        b.draw_elements(mode.into(), refs as i32, ty, at, &SliceMemory(&mem)).unwrap();
        assert_eq!(b.framebuffer().color, reference, "case {case}: glDrawElements from client memory");

        // glDrawElements from buffer objects (pointers are offsets; no client memory at all).
        let mut c = context(precision, lit, cm);
        c.bind_buffer(GL_ARRAY_BUFFER, 1).unwrap();
        c.buffer_data(GL_ARRAY_BUFFER, data.len() as isize, Some(&data), GL_STATIC_DRAW).unwrap();
        c.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, 2).unwrap();
        let ib = index_bytes(&m.idx, ty);
        c.buffer_data(GL_ELEMENT_ARRAY_BUFFER, ib.len() as isize, Some(&ib), GL_STATIC_DRAW).unwrap();
        set_pointers(&mut c, stride as i32, 0);
        c.draw_elements(mode.into(), refs as i32, ty, 0, &NoClientMemory).unwrap();
        assert_eq!(c.framebuffer().color, reference, "case {case}: glDrawElements from buffer objects");

        // glDrawArrays of the vertices expanded in index order.
        let mut d = context(precision, lit, cm);
        let expanded: Vec<u8> =
            m.idx.iter().flat_map(|&i| data[i as usize * stride..(i as usize + 1) * stride].to_vec()).collect();
        set_pointers(&mut d, stride as i32, 0);
        d.draw_arrays(mode.into(), 0, refs as i32, &SliceMemory(&expanded)).unwrap();
        assert_eq!(d.framebuffer().color, reference, "case {case}: glDrawArrays");
    }
}

#[test]
fn hostile_arrays_draw_nothing() {
    let mut r = Rng(5);
    let small = vec![0x3fu8; 64];
    for case in 0..400 {
        let mut c = Context::with_size(ContextConfig::default(), 16, 16);
        let stride = r.pick(&[0, 1, 3, 7, 4096, i32::MAX]);
        let pointer = r.pick(&[0usize, 1, 60, usize::MAX - 3, usize::MAX]);
        let ty = r.pick(&[GL_FLOAT, GL_DOUBLE, GL_SHORT, GL_INT, GL_HALF_FLOAT]);
        let _ = c.array_pointer(ArrayKind::Vertex, r.pick(&[2, 3, 4]), ty, stride, pointer);
        let _ = c.array_pointer(ArrayKind::Color, r.pick(&[3, 4, GL_BGRA as i32]), GL_UNSIGNED_BYTE, stride, pointer);
        c.enable_client_state(GL_VERTEX_ARRAY, true).unwrap();
        c.enable_client_state(GL_COLOR_ARRAY, r.coin()).unwrap();
        if r.coin() {
            c.bind_buffer(GL_ARRAY_BUFFER, 3).unwrap();
            let n = r.pick(&[0isize, 5, 64]);
            c.buffer_data(GL_ARRAY_BUFFER, n, None, GL_DYNAMIC_DRAW).unwrap();
            let _ = c.array_pointer(ArrayKind::Vertex, 2, GL_FLOAT, stride, pointer);
        }
        let mem = SliceMemory(&small);
        let count = r.pick(&[1, 3, 1000, i32::MAX]);
        let first = r.pick(&[0, 1, i32::MAX - 1]);
        let mode = r.pick(&[GL_POINTS, GL_TRIANGLES, GL_LINE_LOOP, GL_POLYGON]);
        let _ = c.draw_arrays(mode, first, count, &mem);
        let _ = c.draw_elements(mode, count, GL_UNSIGNED_INT, r.pick(&[0, 8, usize::MAX]), &mem);
        let _ = c.array_element(r.pick(&[0, 5, i32::MAX]), &mem);
        let _ = c.get_error();
        // Whatever was readable drew within the framebuffer; nothing panicked, and the context still works.
        c.clear(ClearMask::COLOR).unwrap();
        c.color(Vec4::ONE); // glArrayElement may have set the current colour from the array
        c.rect([-1.0, -1.0, 1.0, 1.0]).unwrap();
        assert!(c.framebuffer().color.iter().all(|&p| p == [255; 4]), "case {case}");
    }
}

/// A 2_10_10_10_REV word: x in the low 10 bits, w in the top 2.
fn pack(c: [i32; 4]) -> u32 {
    (c[0] as u32 & 1023) | (c[1] as u32 & 1023) << 10 | (c[2] as u32 & 1023) << 20 | (c[3] as u32 & 3) << 30
}

/// The components of a word as the test reads the spec (ARB_vertex_type_2_10_10_10_rev) and llvmpipe's fetch:
/// sign-extended or not, and normalized by the f32 reciprocal of 2ᵇ⁻¹ − 1 (clamped at −1) or 2ᵇ − 1.
fn unpack(word: u32, signed: bool, unit: bool) -> [f32; 4] {
    let mut out = [0.0; 4];
    for (k, (shift, bits)) in [(0, 10), (10, 10), (20, 10), (30, 2)].into_iter().enumerate() {
        let raw = (word >> shift) & ((1u32 << bits) - 1);
        let c = if signed && raw >> (bits - 1) != 0 { raw as i32 - (1 << bits) } else { raw as i32 };
        let max = if signed { (1 << (bits - 1)) - 1 } else { (1 << bits) - 1 };
        out[k] = if unit { (c as f32 * (1.0 / max as f32)).max(-1.0) } else { c as f32 };
    }
    out
}

#[test]
fn packed_arrays_equal_their_decoded_vertices() {
    let mut r = Rng(29);
    for case in 0..16 {
        let signed = case % 2 == 0;
        let bgra = case % 4 >= 2;
        let ty = if signed { GL_INT_2_10_10_10_REV } else { GL_UNSIGNED_INT_2_10_10_10_REV };
        let n = 3 + (r.next() % 20) as usize;
        // Positions in -511 .. 511 (signed) or 0 .. 1023 (unsigned), w 1 (2 or 3 for some unsigned vertices);
        // colours anywhere in the range.
        let mut pos = Vec::new();
        let mut col = Vec::new();
        for _ in 0..n {
            let c = |r: &mut Rng| (r.next() % 1024) as i32 - if signed { 512 } else { 0 };
            let w = if signed { 1 } else { 1 + (r.next() % 3) as i32 };
            let xy = |r: &mut Rng| {
                if signed { (r.next() % 1000) as i32 - 500 } else { (r.next() % (1023 / w as u64)) as i32 * w }
            };
            pos.push(pack([xy(&mut r), xy(&mut r), (r.next() % 200) as i32, w]));
            col.push(pack([c(&mut r), c(&mut r), c(&mut r), (r.next() % 4) as i32]));
        }
        let mut mem: Vec<u8> = pos.iter().flat_map(|w| w.to_ne_bytes()).collect();
        mem.extend(col.iter().flat_map(|w| w.to_ne_bytes()));
        let colors_at = 4 * n;
        let setup = |c: &mut Context| {
            c.matrix_mode(softgl::MatrixMode::Projection).unwrap();
            if signed {
                c.ortho(-512.0, 512.0, -512.0, 512.0, -1024.0, 1024.0).unwrap();
            } else {
                c.ortho(0.0, 1024.0, 0.0, 1024.0, -1024.0, 1024.0).unwrap();
            }
            c.matrix_mode(softgl::MatrixMode::ModelView).unwrap();
        };
        let mode = [Primitive::TriangleFan, Primitive::Triangles, Primitive::LineLoop, Primitive::Points][case % 4];

        // The reference: the decoded values one by one.
        let mut a = Context::with_size(ContextConfig::default(), W, H);
        setup(&mut a);
        a.begin(mode).unwrap();
        for i in 0..n {
            let mut rgba = unpack(col[i], signed, true);
            if bgra {
                rgba.swap(0, 2);
            }
            a.color(Vec4::from_array(rgba));
            a.vertex(Vec4::from_array(unpack(pos[i], signed, false)).as_dvec4());
        }
        a.end().unwrap();
        let reference = a.framebuffer().color.clone();
        assert!(reference.iter().any(|p| p[..3] != [0, 0, 0]), "case {case}: something is drawn");

        let arrays = |c: &mut Context| {
            setup(c);
            c.array_pointer(ArrayKind::Vertex, 4, ty, 0, 0).unwrap();
            c.array_pointer(ArrayKind::Color, if bgra { GL_BGRA as i32 } else { 4 }, ty, 0, colors_at).unwrap();
            c.enable_client_state(GL_VERTEX_ARRAY, true).unwrap();
            c.enable_client_state(GL_COLOR_ARRAY, true).unwrap();
        };
        // glDrawArrays.
        let mut b = Context::with_size(ContextConfig::default(), W, H);
        arrays(&mut b);
        b.draw_arrays(mode.into(), 0, n as i32, &SliceMemory(&mem)).unwrap();
        assert_eq!(b.framebuffer().color, reference, "case {case}: glDrawArrays");

        // A display list compiled from glDrawArrays (Mesa 22 reads packed arrays wrongly there: softgl decodes them
        // as its draws do).
        let mut l = Context::with_size(ContextConfig::default(), W, H);
        arrays(&mut l);
        l.new_list(1, softgl::context::lists::ListMode::Compile).unwrap();
        l.draw_arrays(mode.into(), 0, n as i32, &SliceMemory(&mem)).unwrap();
        l.end_list().unwrap();
        l.call_list(1).unwrap();
        assert_eq!(l.framebuffer().color, reference, "case {case}: a display list");

        // glArrayElement between glBegin and glEnd, and the current colour it leaves.
        let mut e = Context::with_size(ContextConfig::default(), W, H);
        arrays(&mut e);
        e.begin(mode).unwrap();
        for i in 0..n as i32 {
            e.array_element(i, &SliceMemory(&mem)).unwrap();
        }
        e.end().unwrap();
        assert_eq!(e.framebuffer().color, reference, "case {case}: glArrayElement");
        let mut last = unpack(col[n - 1], signed, true);
        if bgra {
            last.swap(0, 2);
        }
        assert_eq!(e.state().current.color, Vec4::from_array(last), "case {case}: the current colour");
        assert_eq!(e.get_error(), None);
    }
}
