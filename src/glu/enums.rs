//! Every `GLU_*` constant of Mesa's GLU 9.0.2 `<GL/glu.h>` (GLU 1.3 with the NURBS and tessellator names, the
//! GLU 1.1 aliases and the two extensions' macros), in the header's order and groups.
//!
//! `build.rs` turns this file into the `#define`s of `include/GL/glu.h`, so that programs which test
//! `GLU_VERSION_1_3` or `GLU_EXT_nurbs_tessellator` with `#ifdef`, or pass a tessellator or NURBS enum, compile
//! against softgl as against Mesa. The values are GLU's (the numbers every `<GL/glu.h>` carries); that a name is
//! here does not mean softgl implements the functions that take it (CONFORMANCE.md says which do).
//!
//! ```
//! use softgl::glu::enums::*;
//! assert_eq!(GLU_ERROR, GLU_TESS_ERROR); // one callback name shared by the quadrics, the tessellator and NURBS
//! assert_eq!(GLU_INVALID_VALUE, 100901);
//! ```

#![allow(missing_docs, non_upper_case_globals)]

// ----- Extensions: The GLU extensions Mesa's GLU 9.0.2 declares (the NURBS ones).
pub const GLU_EXT_object_space_tess: u32 = 1;
pub const GLU_EXT_nurbs_tessellator: u32 = 1;

// ----- Boolean: GLU's booleans.
pub const GLU_FALSE: u32 = 0;
pub const GLU_TRUE: u32 = 1;

// ----- Version: The GLU versions the header provides (GLU 1.3).
pub const GLU_VERSION_1_1: u32 = 1;
pub const GLU_VERSION_1_2: u32 = 1;
pub const GLU_VERSION_1_3: u32 = 1;

// ----- StringName: gluGetString's names.
pub const GLU_VERSION: u32 = 100800;
pub const GLU_EXTENSIONS: u32 = 100801;

// ----- ErrorCode: GLU's error codes (gluErrorString, the error callbacks).
pub const GLU_INVALID_ENUM: u32 = 100900;
pub const GLU_INVALID_VALUE: u32 = 100901;
pub const GLU_OUT_OF_MEMORY: u32 = 100902;
pub const GLU_INCOMPATIBLE_GL_VERSION: u32 = 100903;
pub const GLU_INVALID_OPERATION: u32 = 100904;

// ----- NurbsDisplay: gluNurbsProperty(GLU_DISPLAY_MODE) values (and GLU_FILL).
pub const GLU_OUTLINE_POLYGON: u32 = 100240;
pub const GLU_OUTLINE_PATCH: u32 = 100241;

// ----- NurbsCallback: gluNurbsCallback's callbacks.
pub const GLU_NURBS_ERROR: u32 = 100103;
pub const GLU_ERROR: u32 = 100103;
pub const GLU_NURBS_BEGIN: u32 = 100164;
pub const GLU_NURBS_BEGIN_EXT: u32 = 100164;
pub const GLU_NURBS_VERTEX: u32 = 100165;
pub const GLU_NURBS_VERTEX_EXT: u32 = 100165;
pub const GLU_NURBS_NORMAL: u32 = 100166;
pub const GLU_NURBS_NORMAL_EXT: u32 = 100166;
pub const GLU_NURBS_COLOR: u32 = 100167;
pub const GLU_NURBS_COLOR_EXT: u32 = 100167;
pub const GLU_NURBS_TEXTURE_COORD: u32 = 100168;
pub const GLU_NURBS_TEX_COORD_EXT: u32 = 100168;
pub const GLU_NURBS_END: u32 = 100169;
pub const GLU_NURBS_END_EXT: u32 = 100169;
pub const GLU_NURBS_BEGIN_DATA: u32 = 100170;
pub const GLU_NURBS_BEGIN_DATA_EXT: u32 = 100170;
pub const GLU_NURBS_VERTEX_DATA: u32 = 100171;
pub const GLU_NURBS_VERTEX_DATA_EXT: u32 = 100171;
pub const GLU_NURBS_NORMAL_DATA: u32 = 100172;
pub const GLU_NURBS_NORMAL_DATA_EXT: u32 = 100172;
pub const GLU_NURBS_COLOR_DATA: u32 = 100173;
pub const GLU_NURBS_COLOR_DATA_EXT: u32 = 100173;
pub const GLU_NURBS_TEXTURE_COORD_DATA: u32 = 100174;
pub const GLU_NURBS_TEX_COORD_DATA_EXT: u32 = 100174;
pub const GLU_NURBS_END_DATA: u32 = 100175;
pub const GLU_NURBS_END_DATA_EXT: u32 = 100175;

// ----- NurbsError: The NURBS errors.
pub const GLU_NURBS_ERROR1: u32 = 100251;
pub const GLU_NURBS_ERROR2: u32 = 100252;
pub const GLU_NURBS_ERROR3: u32 = 100253;
pub const GLU_NURBS_ERROR4: u32 = 100254;
pub const GLU_NURBS_ERROR5: u32 = 100255;
pub const GLU_NURBS_ERROR6: u32 = 100256;
pub const GLU_NURBS_ERROR7: u32 = 100257;
pub const GLU_NURBS_ERROR8: u32 = 100258;
pub const GLU_NURBS_ERROR9: u32 = 100259;
pub const GLU_NURBS_ERROR10: u32 = 100260;
pub const GLU_NURBS_ERROR11: u32 = 100261;
pub const GLU_NURBS_ERROR12: u32 = 100262;
pub const GLU_NURBS_ERROR13: u32 = 100263;
pub const GLU_NURBS_ERROR14: u32 = 100264;
pub const GLU_NURBS_ERROR15: u32 = 100265;
pub const GLU_NURBS_ERROR16: u32 = 100266;
pub const GLU_NURBS_ERROR17: u32 = 100267;
pub const GLU_NURBS_ERROR18: u32 = 100268;
pub const GLU_NURBS_ERROR19: u32 = 100269;
pub const GLU_NURBS_ERROR20: u32 = 100270;
pub const GLU_NURBS_ERROR21: u32 = 100271;
pub const GLU_NURBS_ERROR22: u32 = 100272;
pub const GLU_NURBS_ERROR23: u32 = 100273;
pub const GLU_NURBS_ERROR24: u32 = 100274;
pub const GLU_NURBS_ERROR25: u32 = 100275;
pub const GLU_NURBS_ERROR26: u32 = 100276;
pub const GLU_NURBS_ERROR27: u32 = 100277;
pub const GLU_NURBS_ERROR28: u32 = 100278;
pub const GLU_NURBS_ERROR29: u32 = 100279;
pub const GLU_NURBS_ERROR30: u32 = 100280;
pub const GLU_NURBS_ERROR31: u32 = 100281;
pub const GLU_NURBS_ERROR32: u32 = 100282;
pub const GLU_NURBS_ERROR33: u32 = 100283;
pub const GLU_NURBS_ERROR34: u32 = 100284;
pub const GLU_NURBS_ERROR35: u32 = 100285;
pub const GLU_NURBS_ERROR36: u32 = 100286;
pub const GLU_NURBS_ERROR37: u32 = 100287;

// ----- NurbsProperty: gluNurbsProperty's properties and values.
pub const GLU_AUTO_LOAD_MATRIX: u32 = 100200;
pub const GLU_CULLING: u32 = 100201;
pub const GLU_SAMPLING_TOLERANCE: u32 = 100203;
pub const GLU_DISPLAY_MODE: u32 = 100204;
pub const GLU_PARAMETRIC_TOLERANCE: u32 = 100202;
pub const GLU_SAMPLING_METHOD: u32 = 100205;
pub const GLU_U_STEP: u32 = 100206;
pub const GLU_V_STEP: u32 = 100207;
pub const GLU_NURBS_MODE: u32 = 100160;
pub const GLU_NURBS_MODE_EXT: u32 = 100160;
pub const GLU_NURBS_TESSELLATOR: u32 = 100161;
pub const GLU_NURBS_TESSELLATOR_EXT: u32 = 100161;
pub const GLU_NURBS_RENDERER: u32 = 100162;
pub const GLU_NURBS_RENDERER_EXT: u32 = 100162;

// ----- NurbsSampling: The NURBS sampling methods.
pub const GLU_OBJECT_PARAMETRIC_ERROR: u32 = 100208;
pub const GLU_OBJECT_PARAMETRIC_ERROR_EXT: u32 = 100208;
pub const GLU_OBJECT_PATH_LENGTH: u32 = 100209;
pub const GLU_OBJECT_PATH_LENGTH_EXT: u32 = 100209;
pub const GLU_PATH_LENGTH: u32 = 100215;
pub const GLU_PARAMETRIC_ERROR: u32 = 100216;
pub const GLU_DOMAIN_DISTANCE: u32 = 100217;

// ----- NurbsTrim: The NURBS trimming curve types.
pub const GLU_MAP1_TRIM_2: u32 = 100210;
pub const GLU_MAP1_TRIM_3: u32 = 100211;

// ----- QuadricDrawStyle: gluQuadricDrawStyle's styles (GLU_FILL is also a NURBS display mode).
pub const GLU_POINT: u32 = 100010;
pub const GLU_LINE: u32 = 100011;
pub const GLU_FILL: u32 = 100012;
pub const GLU_SILHOUETTE: u32 = 100013;

// ----- QuadricCallback: gluQuadricCallback's callbacks: GLU_ERROR (100103, as GLU_TESS_ERROR and GLU_NURBS_ERROR).

// ----- QuadricNormal: gluQuadricNormals's modes.
pub const GLU_SMOOTH: u32 = 100000;
pub const GLU_FLAT: u32 = 100001;
pub const GLU_NONE: u32 = 100002;

// ----- QuadricOrientation: gluQuadricOrientation's orientations.
pub const GLU_OUTSIDE: u32 = 100020;
pub const GLU_INSIDE: u32 = 100021;

// ----- TessCallback: gluTessCallback's callbacks (and their GLU 1.1 names).
pub const GLU_TESS_BEGIN: u32 = 100100;
pub const GLU_BEGIN: u32 = 100100;
pub const GLU_TESS_VERTEX: u32 = 100101;
pub const GLU_VERTEX: u32 = 100101;
pub const GLU_TESS_END: u32 = 100102;
pub const GLU_END: u32 = 100102;
pub const GLU_TESS_ERROR: u32 = 100103;
pub const GLU_TESS_EDGE_FLAG: u32 = 100104;
pub const GLU_EDGE_FLAG: u32 = 100104;
pub const GLU_TESS_COMBINE: u32 = 100105;
pub const GLU_TESS_BEGIN_DATA: u32 = 100106;
pub const GLU_TESS_VERTEX_DATA: u32 = 100107;
pub const GLU_TESS_END_DATA: u32 = 100108;
pub const GLU_TESS_ERROR_DATA: u32 = 100109;
pub const GLU_TESS_EDGE_FLAG_DATA: u32 = 100110;
pub const GLU_TESS_COMBINE_DATA: u32 = 100111;

// ----- TessContour: gluNextContour's contour types.
pub const GLU_CW: u32 = 100120;
pub const GLU_CCW: u32 = 100121;
pub const GLU_INTERIOR: u32 = 100122;
pub const GLU_EXTERIOR: u32 = 100123;
pub const GLU_UNKNOWN: u32 = 100124;

// ----- TessProperty: gluTessProperty's properties.
pub const GLU_TESS_WINDING_RULE: u32 = 100140;
pub const GLU_TESS_BOUNDARY_ONLY: u32 = 100141;
pub const GLU_TESS_TOLERANCE: u32 = 100142;

// ----- TessError: The tessellator's errors (GLU_TESS_ERROR1..8 and their names).
pub const GLU_TESS_ERROR1: u32 = 100151;
pub const GLU_TESS_ERROR2: u32 = 100152;
pub const GLU_TESS_ERROR3: u32 = 100153;
pub const GLU_TESS_ERROR4: u32 = 100154;
pub const GLU_TESS_ERROR5: u32 = 100155;
pub const GLU_TESS_ERROR6: u32 = 100156;
pub const GLU_TESS_ERROR7: u32 = 100157;
pub const GLU_TESS_ERROR8: u32 = 100158;
pub const GLU_TESS_MISSING_BEGIN_POLYGON: u32 = 100151;
pub const GLU_TESS_MISSING_BEGIN_CONTOUR: u32 = 100152;
pub const GLU_TESS_MISSING_END_POLYGON: u32 = 100153;
pub const GLU_TESS_MISSING_END_CONTOUR: u32 = 100154;
pub const GLU_TESS_COORD_TOO_LARGE: u32 = 100155;
pub const GLU_TESS_NEED_COMBINE_CALLBACK: u32 = 100156;

// ----- TessWinding: GLU_TESS_WINDING_RULE's values.
pub const GLU_TESS_WINDING_ODD: u32 = 100130;
pub const GLU_TESS_WINDING_NONZERO: u32 = 100131;
pub const GLU_TESS_WINDING_POSITIVE: u32 = 100132;
pub const GLU_TESS_WINDING_NEGATIVE: u32 = 100133;
pub const GLU_TESS_WINDING_ABS_GEQ_TWO: u32 = 100134;
pub const GLU_TESS_MAX_COORD: f64 = 1.0e150;
