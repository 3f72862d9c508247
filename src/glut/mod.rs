//! GLUT (placeholder module list of the shapes branch; the glut helper's mod.rs replaces it at merge).

pub mod shapes;
pub mod teaset;
