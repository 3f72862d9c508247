//! OSMesaGetProcAddress's table: every exported entry point by name.
//!
//! `every_export_is_listed` checks this list against the `extern "C"` functions of `ffi/`.

use super::osmesa::OSMESAproc;
use super::{gl, glu, osmesa};

/// The address of the exported function `name`, or None.
pub fn lookup(name: &str) -> OSMESAproc {
    let p: *const () = match name {
        "glMatrixMode" => gl::glMatrixMode as *const (),
        "glLoadIdentity" => gl::glLoadIdentity as *const (),
        "glLoadMatrixf" => gl::glLoadMatrixf as *const (),
        "glLoadMatrixd" => gl::glLoadMatrixd as *const (),
        "glMultMatrixf" => gl::glMultMatrixf as *const (),
        "glMultMatrixd" => gl::glMultMatrixd as *const (),
        "glPushMatrix" => gl::glPushMatrix as *const (),
        "glPopMatrix" => gl::glPopMatrix as *const (),
        "glTranslatef" => gl::glTranslatef as *const (),
        "glTranslated" => gl::glTranslated as *const (),
        "glRotatef" => gl::glRotatef as *const (),
        "glRotated" => gl::glRotated as *const (),
        "glScalef" => gl::glScalef as *const (),
        "glScaled" => gl::glScaled as *const (),
        "glOrtho" => gl::glOrtho as *const (),
        "glFrustum" => gl::glFrustum as *const (),
        "glViewport" => gl::glViewport as *const (),
        "glDepthRange" => gl::glDepthRange as *const (),
        "glScissor" => gl::glScissor as *const (),
        "glBegin" => gl::glBegin as *const (),
        "glEnd" => gl::glEnd as *const (),
        "glVertex2s" => gl::glVertex2s as *const (),
        "glVertex2sv" => gl::glVertex2sv as *const (),
        "glVertex2i" => gl::glVertex2i as *const (),
        "glVertex2iv" => gl::glVertex2iv as *const (),
        "glVertex2f" => gl::glVertex2f as *const (),
        "glVertex2fv" => gl::glVertex2fv as *const (),
        "glVertex2d" => gl::glVertex2d as *const (),
        "glVertex2dv" => gl::glVertex2dv as *const (),
        "glVertex3s" => gl::glVertex3s as *const (),
        "glVertex3sv" => gl::glVertex3sv as *const (),
        "glVertex3i" => gl::glVertex3i as *const (),
        "glVertex3iv" => gl::glVertex3iv as *const (),
        "glVertex3f" => gl::glVertex3f as *const (),
        "glVertex3fv" => gl::glVertex3fv as *const (),
        "glVertex3d" => gl::glVertex3d as *const (),
        "glVertex3dv" => gl::glVertex3dv as *const (),
        "glVertex4s" => gl::glVertex4s as *const (),
        "glVertex4sv" => gl::glVertex4sv as *const (),
        "glVertex4i" => gl::glVertex4i as *const (),
        "glVertex4iv" => gl::glVertex4iv as *const (),
        "glVertex4f" => gl::glVertex4f as *const (),
        "glVertex4fv" => gl::glVertex4fv as *const (),
        "glVertex4d" => gl::glVertex4d as *const (),
        "glVertex4dv" => gl::glVertex4dv as *const (),
        "glColor3b" => gl::glColor3b as *const (),
        "glColor3bv" => gl::glColor3bv as *const (),
        "glColor3s" => gl::glColor3s as *const (),
        "glColor3sv" => gl::glColor3sv as *const (),
        "glColor3i" => gl::glColor3i as *const (),
        "glColor3iv" => gl::glColor3iv as *const (),
        "glColor3f" => gl::glColor3f as *const (),
        "glColor3fv" => gl::glColor3fv as *const (),
        "glColor3d" => gl::glColor3d as *const (),
        "glColor3dv" => gl::glColor3dv as *const (),
        "glColor3ub" => gl::glColor3ub as *const (),
        "glColor3ubv" => gl::glColor3ubv as *const (),
        "glColor3us" => gl::glColor3us as *const (),
        "glColor3usv" => gl::glColor3usv as *const (),
        "glColor3ui" => gl::glColor3ui as *const (),
        "glColor3uiv" => gl::glColor3uiv as *const (),
        "glColor4b" => gl::glColor4b as *const (),
        "glColor4bv" => gl::glColor4bv as *const (),
        "glColor4s" => gl::glColor4s as *const (),
        "glColor4sv" => gl::glColor4sv as *const (),
        "glColor4i" => gl::glColor4i as *const (),
        "glColor4iv" => gl::glColor4iv as *const (),
        "glColor4f" => gl::glColor4f as *const (),
        "glColor4fv" => gl::glColor4fv as *const (),
        "glColor4d" => gl::glColor4d as *const (),
        "glColor4dv" => gl::glColor4dv as *const (),
        "glColor4ub" => gl::glColor4ub as *const (),
        "glColor4ubv" => gl::glColor4ubv as *const (),
        "glColor4us" => gl::glColor4us as *const (),
        "glColor4usv" => gl::glColor4usv as *const (),
        "glColor4ui" => gl::glColor4ui as *const (),
        "glColor4uiv" => gl::glColor4uiv as *const (),
        "glNormal3b" => gl::glNormal3b as *const (),
        "glNormal3bv" => gl::glNormal3bv as *const (),
        "glNormal3s" => gl::glNormal3s as *const (),
        "glNormal3sv" => gl::glNormal3sv as *const (),
        "glNormal3i" => gl::glNormal3i as *const (),
        "glNormal3iv" => gl::glNormal3iv as *const (),
        "glNormal3f" => gl::glNormal3f as *const (),
        "glNormal3fv" => gl::glNormal3fv as *const (),
        "glNormal3d" => gl::glNormal3d as *const (),
        "glNormal3dv" => gl::glNormal3dv as *const (),
        "glClear" => gl::glClear as *const (),
        "glClearColor" => gl::glClearColor as *const (),
        "glClearDepth" => gl::glClearDepth as *const (),
        "glEnable" => gl::glEnable as *const (),
        "glDisable" => gl::glDisable as *const (),
        "glIsEnabled" => gl::glIsEnabled as *const (),
        "glDepthFunc" => gl::glDepthFunc as *const (),
        "glDepthMask" => gl::glDepthMask as *const (),
        "glColorMask" => gl::glColorMask as *const (),
        "glCullFace" => gl::glCullFace as *const (),
        "glFrontFace" => gl::glFrontFace as *const (),
        "glShadeModel" => gl::glShadeModel as *const (),
        "glPolygonMode" => gl::glPolygonMode as *const (),
        "glPointSize" => gl::glPointSize as *const (),
        "glLineWidth" => gl::glLineWidth as *const (),
        "glHint" => gl::glHint as *const (),
        "glPixelStorei" => gl::glPixelStorei as *const (),
        "glPixelStoref" => gl::glPixelStoref as *const (),
        "glGetError" => gl::glGetError as *const (),
        "glGetBooleanv" => gl::glGetBooleanv as *const (),
        "glGetIntegerv" => gl::glGetIntegerv as *const (),
        "glGetFloatv" => gl::glGetFloatv as *const (),
        "glGetDoublev" => gl::glGetDoublev as *const (),
        "glGetString" => gl::glGetString as *const (),
        "glFlush" => gl::glFlush as *const (),
        "glFinish" => gl::glFinish as *const (),
        "glReadPixels" => gl::glReadPixels as *const (),
        "glLightfv" => gl::glLightfv as *const (),
        "glLightiv" => gl::glLightiv as *const (),
        "glLightf" => gl::glLightf as *const (),
        "glLighti" => gl::glLighti as *const (),
        "glGetLightfv" => gl::glGetLightfv as *const (),
        "glGetLightiv" => gl::glGetLightiv as *const (),
        "glMaterialfv" => gl::glMaterialfv as *const (),
        "glMaterialiv" => gl::glMaterialiv as *const (),
        "glMaterialf" => gl::glMaterialf as *const (),
        "glMateriali" => gl::glMateriali as *const (),
        "glGetMaterialfv" => gl::glGetMaterialfv as *const (),
        "glGetMaterialiv" => gl::glGetMaterialiv as *const (),
        "glLightModelfv" => gl::glLightModelfv as *const (),
        "glLightModeliv" => gl::glLightModeliv as *const (),
        "glLightModelf" => gl::glLightModelf as *const (),
        "glLightModeli" => gl::glLightModeli as *const (),
        "glColorMaterial" => gl::glColorMaterial as *const (),
        "gluPerspective" => glu::gluPerspective as *const (),
        "gluLookAt" => glu::gluLookAt as *const (),
        "gluOrtho2D" => glu::gluOrtho2D as *const (),
        "gluPickMatrix" => glu::gluPickMatrix as *const (),
        "gluProject" => glu::gluProject as *const (),
        "gluUnProject" => glu::gluUnProject as *const (),
        "gluErrorString" => glu::gluErrorString as *const (),
        "gluGetString" => glu::gluGetString as *const (),
        "OSMesaCreateContext" => osmesa::OSMesaCreateContext as *const (),
        "OSMesaCreateContextExt" => osmesa::OSMesaCreateContextExt as *const (),
        "OSMesaCreateContextAttribs" => osmesa::OSMesaCreateContextAttribs as *const (),
        "OSMesaDestroyContext" => osmesa::OSMesaDestroyContext as *const (),
        "OSMesaMakeCurrent" => osmesa::OSMesaMakeCurrent as *const (),
        "OSMesaGetCurrentContext" => osmesa::OSMesaGetCurrentContext as *const (),
        "OSMesaPixelStore" => osmesa::OSMesaPixelStore as *const (),
        "OSMesaGetIntegerv" => osmesa::OSMesaGetIntegerv as *const (),
        "OSMesaGetDepthBuffer" => osmesa::OSMesaGetDepthBuffer as *const (),
        "OSMesaGetColorBuffer" => osmesa::OSMesaGetColorBuffer as *const (),
        "OSMesaGetProcAddress" => osmesa::OSMesaGetProcAddress as *const (),
        _ => return None,
    };
    // SAFETY: `p` is the address of an `extern "C"` function; the caller casts it back to its real signature
    // before calling, as GetProcAddress's contract says.
    Some(unsafe { std::mem::transmute::<*const (), unsafe extern "C" fn()>(p) })
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_export_is_listed() {
        let mut missing = Vec::new();
        for src in [include_str!("gl.rs"), include_str!("glu.rs"), include_str!("osmesa.rs")] {
            for line in src.lines() {
                let Some(rest) = line.split("extern \"C\" fn ").nth(1) else {
                    continue;
                };
                if !line.starts_with("pub ") {
                    continue;
                }
                let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                if super::lookup(&name).is_none() {
                    missing.push(name);
                }
            }
        }
        assert!(missing.is_empty(), "not in OSMesaGetProcAddress's table: {missing:?}");
        assert!(super::lookup("glNoSuchFunction").is_none());
    }
}
