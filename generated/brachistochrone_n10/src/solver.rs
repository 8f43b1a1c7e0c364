//!The SCvx solver of `brachistochrone_n10`: subproblem layout, conic KKT pattern and the [`Solver`] with all its storage.
#![allow(clippy::unreadable_literal, clippy::large_stack_arrays)]
use crate::model::{self, NODES, NU, NX, Real};
use ::solver_core::Float;
use ::solver_core::conic::{ConicDims, KktPattern, NO_PARENT};
use ::solver_core::discretize::Dynamics;
use ::solver_core::scvx::{
    self, Buffers, ConstraintLayout, Layout, Model, Observer, SubproblemDims, SubproblemPattern,
    Summary, TimeLayout, Workspace,
};
///Second-order cone sizes.
pub static SOC: [usize; 0] = [];
///KKT permutation.
pub static PERM: [usize; 136] = [
    130, 0, 76, 49, 4, 131, 1, 77, 50, 5, 78, 51, 132, 2, 3, 40, 6, 79, 52, 8, 81, 54, 41, 80, 53,
    9, 10, 83, 56, 13, 84, 57, 42, 82, 55, 12, 14, 85, 58, 16, 87, 60, 43, 86, 59, 17, 18, 89, 62,
    21, 90, 63, 44, 88, 61, 20, 22, 91, 64, 24, 93, 66, 45, 92, 65, 25, 26, 95, 68, 29, 96, 69, 46,
    94, 67, 28, 30, 97, 70, 133, 36, 100, 73, 32, 99, 72, 47, 98, 71, 134, 37, 101, 74, 33, 34,
    102, 75, 38, 39, 48, 129, 128, 127, 35, 126, 124, 125, 31, 123, 122, 121, 27, 120, 118, 119,
    23, 117, 116, 115, 19, 114, 112, 113, 15, 111, 110, 109, 11, 108, 7, 103, 104, 106, 107, 223,
    105,
];
///Inverse KKT permutation.
pub static IPERM: [usize; 278] = [
    1, 6, 13, 14, 4, 9, 16, 129, 19, 25, 26, 127, 35, 29, 36, 123, 39, 45, 46, 119, 55, 49, 56,
    115, 59, 65, 66, 111, 75, 69, 76, 107, 83, 93, 94, 103, 80, 90, 97, 98, 15, 22, 32, 42, 52, 62,
    72, 86, 99, 3, 8, 11, 18, 24, 21, 34, 28, 31, 38, 44, 41, 54, 48, 51, 58, 64, 61, 74, 68, 71,
    78, 88, 85, 82, 92, 96, 2, 7, 10, 17, 23, 20, 33, 27, 30, 37, 43, 40, 53, 47, 50, 57, 63, 60,
    73, 67, 70, 77, 87, 84, 81, 91, 95, 130, 131, 135, 132, 133, 128, 126, 125, 124, 121, 122, 120,
    118, 117, 116, 113, 114, 112, 110, 109, 108, 105, 106, 104, 102, 101, 100, 0, 5, 12, 79, 89,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, 134,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
];
///Elimination tree.
pub static ETREE: [usize; 136] = [
    1, 130, 130, 130, 130, 6, 131, 131, 131, 131, 135, 135, 13, 130, 130, 130, 128, 132, 132, 126,
    128, 128, 128, 133, 133, 125, 124, 125, 125, 122, 124, 124, 124, 126, 126, 121, 120, 121, 121,
    118, 120, 120, 120, 122, 122, 117, 116, 117, 117, 114, 116, 116, 116, 118, 118, 113, 112, 113,
    113, 110, 112, 112, 112, 114, 114, 109, 108, 109, 109, 106, 108, 108, 108, 110, 110, 105, 104,
    105, 105, 80, 102, 102, 102, 102, 104, 104, 104, 106, 106, 90, 101, 101, 101, 101, 100, 100,
    100, 100, 100, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115,
    116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134,
    135, NO_PARENT,
];
///KKT column pointers.
pub static KKT_COLPTR: [usize; 137] = [
    0, 1, 3, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14, 15, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28,
    29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52,
    53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76,
    77, 78, 79, 80, 81, 82, 83, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 96, 97, 98, 99, 100, 101,
    102, 103, 104, 105, 112, 120, 128, 132, 139, 147, 155, 159, 166, 174, 182, 186, 193, 201, 209,
    213, 220, 228, 236, 240, 247, 255, 263, 267, 274, 282, 290, 294, 301, 303, 312, 321, 330, 339,
    349, 357,
];
///KKT row indices.
pub static KKT_ROWVAL: [usize; 357] = [
    0, 0, 1, 2, 3, 4, 5, 5, 6, 7, 8, 9, 10, 11, 12, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23,
    24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47,
    48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71,
    72, 73, 74, 75, 76, 77, 78, 79, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 89, 90, 91, 92, 93,
    94, 95, 96, 97, 98, 99, 94, 95, 96, 97, 98, 99, 100, 90, 91, 92, 93, 94, 98, 99, 101, 80, 81,
    82, 83, 94, 98, 99, 102, 100, 101, 102, 103, 76, 84, 85, 86, 94, 103, 104, 75, 76, 77, 78, 83,
    86, 103, 105, 69, 76, 86, 87, 88, 93, 103, 106, 104, 105, 106, 107, 66, 70, 71, 72, 76, 107,
    108, 65, 66, 67, 68, 69, 72, 107, 109, 59, 66, 72, 73, 74, 75, 107, 110, 108, 109, 110, 111,
    56, 60, 61, 62, 66, 111, 112, 55, 56, 57, 58, 59, 62, 111, 113, 49, 56, 62, 63, 64, 65, 111,
    114, 112, 113, 114, 115, 46, 50, 51, 52, 56, 115, 116, 45, 46, 47, 48, 49, 52, 115, 117, 39,
    46, 52, 53, 54, 55, 115, 118, 116, 117, 118, 119, 36, 40, 41, 42, 46, 119, 120, 35, 36, 37, 38,
    39, 42, 119, 121, 29, 36, 42, 43, 44, 45, 119, 122, 120, 121, 122, 123, 26, 30, 31, 32, 36,
    123, 124, 25, 26, 27, 28, 29, 32, 123, 125, 19, 26, 32, 33, 34, 35, 123, 126, 124, 125, 126,
    127, 16, 20, 21, 22, 26, 127, 128, 128, 129, 1, 2, 3, 4, 13, 14, 15, 129, 130, 6, 7, 8, 9, 13,
    14, 15, 129, 131, 4, 16, 17, 18, 19, 22, 127, 129, 132, 9, 16, 22, 23, 24, 25, 127, 129, 133,
    15, 22, 32, 42, 52, 62, 72, 86, 99, 134, 10, 11, 13, 14, 15, 16, 129, 135,
];
///KKT slots of `P`.
pub static P_MAP: [usize; 49] = [
    2, 8, 16, 17, 5, 11, 19, 302, 22, 28, 29, 293, 38, 32, 39, 266, 42, 48, 49, 239, 58, 52, 59,
    212, 62, 68, 69, 185, 78, 72, 79, 158, 87, 98, 99, 131, 84, 95, 102, 103, 18, 25, 35, 45, 55,
    65, 75, 90, 104,
];
///KKT slots of `A`.
pub static A_MAP: [usize; 212] = [
    303, 1, 312, 7, 307, 316, 351, 15, 308, 317, 352, 306, 321, 315, 330, 354, 322, 331, 294, 310,
    319, 355, 328, 337, 301, 325, 282, 335, 274, 298, 283, 275, 267, 327, 336, 299, 292, 291, 290,
    287, 247, 278, 255, 271, 248, 256, 240, 288, 280, 272, 264, 265, 263, 251, 228, 260, 220, 244,
    229, 221, 213, 253, 261, 245, 238, 237, 236, 233, 193, 224, 201, 217, 194, 202, 186, 234, 226,
    218, 210, 211, 209, 197, 174, 206, 166, 190, 175, 167, 159, 199, 207, 191, 184, 183, 182, 179,
    139, 170, 147, 163, 140, 148, 132, 180, 172, 164, 156, 157, 155, 143, 123, 152, 115, 136, 124,
    116, 105, 145, 153, 137, 130, 129, 128, 120, 83, 112, 94, 108, 125, 117, 109, 309, 318, 353,
    326, 332, 297, 284, 279, 270, 252, 257, 243, 230, 225, 216, 198, 203, 189, 176, 171, 162, 144,
    149, 135, 126, 118, 110, 305, 314, 350, 324, 334, 296, 286, 277, 269, 250, 259, 242, 232, 223,
    215, 196, 205, 188, 178, 169, 161, 142, 151, 134, 122, 114, 107, 304, 313, 349, 323, 333, 295,
    285, 276, 268, 249, 258, 241, 231, 222, 214, 195, 204, 187, 177, 168, 160, 141, 150, 133, 121,
    113, 106,
];
///KKT slots of `G`.
pub static G_MAP: [usize; 151] = [
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, 339,
    NO_PARENT, NO_PARENT, 340, NO_PARENT, NO_PARENT, 341, NO_PARENT, NO_PARENT, 342, NO_PARENT,
    NO_PARENT, 343, NO_PARENT, NO_PARENT, 344, NO_PARENT, NO_PARENT, 345, NO_PARENT, NO_PARENT,
    346, NO_PARENT, NO_PARENT, 347, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT,
];
///KKT slots of the diagonal.
pub static DIAG_MAP: [usize; 278] = [
    2, 8, 16, 17, 5, 11, 19, 302, 22, 28, 29, 293, 38, 32, 39, 266, 42, 48, 49, 239, 58, 52, 59,
    212, 62, 68, 69, 185, 78, 72, 79, 158, 87, 98, 99, 131, 84, 95, 102, 103, 18, 25, 35, 45, 55,
    65, 75, 90, 104, 4, 10, 13, 21, 27, 24, 37, 31, 34, 41, 47, 44, 57, 51, 54, 61, 67, 64, 77, 71,
    74, 81, 92, 89, 86, 97, 101, 3, 9, 12, 20, 26, 23, 36, 30, 33, 40, 46, 43, 56, 50, 53, 60, 66,
    63, 76, 70, 73, 80, 91, 88, 85, 96, 100, 311, 320, 356, 329, 338, 300, 289, 281, 273, 254, 262,
    246, 235, 227, 219, 200, 208, 192, 181, 173, 165, 146, 154, 138, 127, 119, 111, 0, 6, 14, 82,
    93, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, 348,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
];
///KKT slots of the cone blocks.
pub static SOC_MAP: [usize; 0] = [];
///Column pointers of `L`.
pub static L_COLPTR: [usize; 137] = [
    0, 1, 2, 3, 4, 6, 7, 8, 9, 10, 12, 13, 14, 15, 18, 21, 25, 29, 30, 31, 33, 34, 35, 39, 40, 41,
    43, 47, 48, 49, 51, 52, 53, 57, 58, 59, 61, 65, 66, 67, 69, 70, 71, 75, 76, 77, 79, 83, 84, 85,
    87, 88, 89, 93, 94, 95, 97, 101, 102, 103, 105, 106, 107, 111, 112, 113, 115, 119, 120, 121,
    123, 124, 125, 129, 130, 131, 133, 137, 138, 139, 140, 141, 142, 143, 145, 146, 147, 151, 152,
    153, 154, 155, 156, 157, 159, 163, 164, 165, 166, 169, 173, 178, 183, 188, 192, 197, 202, 207,
    211, 216, 221, 226, 230, 235, 240, 245, 249, 254, 259, 264, 268, 273, 278, 283, 287, 292, 297,
    302, 306, 311, 317, 322, 326, 329, 331, 332, 332,
];
///Row indices of `L`.
pub static L_ROWVAL: [usize; 332] = [
    1, 130, 130, 130, 130, 132, 6, 131, 131, 131, 131, 133, 135, 135, 13, 130, 131, 135, 130, 131,
    135, 130, 131, 134, 135, 128, 132, 133, 135, 132, 132, 126, 132, 128, 128, 128, 132, 133, 134,
    133, 133, 125, 133, 124, 125, 126, 128, 125, 125, 122, 125, 124, 124, 124, 125, 126, 134, 126,
    126, 121, 126, 120, 121, 122, 124, 121, 121, 118, 121, 120, 120, 120, 121, 122, 134, 122, 122,
    117, 122, 116, 117, 118, 120, 117, 117, 114, 117, 116, 116, 116, 117, 118, 134, 118, 118, 113,
    118, 112, 113, 114, 116, 113, 113, 110, 113, 112, 112, 112, 113, 114, 134, 114, 114, 109, 114,
    108, 109, 110, 112, 109, 109, 106, 109, 108, 108, 108, 109, 110, 134, 110, 110, 105, 110, 104,
    105, 106, 108, 105, 105, 80, 102, 102, 102, 102, 105, 104, 104, 104, 105, 106, 134, 106, 106,
    90, 101, 101, 101, 101, 106, 100, 101, 102, 104, 100, 100, 100, 100, 101, 102, 100, 101, 102,
    134, 101, 102, 103, 104, 134, 102, 103, 104, 106, 134, 103, 104, 105, 106, 134, 104, 105, 106,
    134, 105, 106, 107, 108, 134, 106, 107, 108, 110, 134, 107, 108, 109, 110, 134, 108, 109, 110,
    134, 109, 110, 111, 112, 134, 110, 111, 112, 114, 134, 111, 112, 113, 114, 134, 112, 113, 114,
    134, 113, 114, 115, 116, 134, 114, 115, 116, 118, 134, 115, 116, 117, 118, 134, 116, 117, 118,
    134, 117, 118, 119, 120, 134, 118, 119, 120, 122, 134, 119, 120, 121, 122, 134, 120, 121, 122,
    134, 121, 122, 123, 124, 134, 122, 123, 124, 126, 134, 123, 124, 125, 126, 134, 124, 125, 126,
    134, 125, 126, 127, 128, 134, 126, 127, 128, 133, 134, 127, 128, 132, 133, 134, 128, 132, 133,
    134, 129, 132, 133, 134, 135, 130, 131, 132, 133, 134, 135, 131, 132, 133, 134, 135, 132, 133,
    134, 135, 133, 134, 135, 134, 135, 135,
];
///Row pointers of the row index of `L`.
pub static LROW_PTR: [usize; 137] = [
    0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3,
    3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3,
    3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5,
    5, 5, 5, 5, 5, 11, 19, 28, 31, 40, 49, 60, 63, 72, 81, 92, 95, 104, 113, 124, 127, 136, 145,
    156, 159, 168, 177, 188, 191, 200, 209, 220, 223, 232, 233, 241, 250, 262, 276, 319, 332,
];
///Columns of the row index of `L`.
pub static LROW_COL: [usize; 332] = [
    0, 5, 12, 79, 89, 94, 95, 96, 97, 98, 99, 90, 91, 92, 93, 94, 98, 99, 100, 80, 81, 82, 83, 94,
    98, 99, 100, 101, 100, 101, 102, 76, 84, 85, 86, 94, 100, 101, 102, 103, 75, 76, 77, 78, 83,
    86, 102, 103, 104, 69, 76, 86, 87, 88, 93, 101, 102, 103, 104, 105, 104, 105, 106, 66, 70, 71,
    72, 76, 104, 105, 106, 107, 65, 66, 67, 68, 69, 72, 106, 107, 108, 59, 66, 72, 73, 74, 75, 105,
    106, 107, 108, 109, 108, 109, 110, 56, 60, 61, 62, 66, 108, 109, 110, 111, 55, 56, 57, 58, 59,
    62, 110, 111, 112, 49, 56, 62, 63, 64, 65, 109, 110, 111, 112, 113, 112, 113, 114, 46, 50, 51,
    52, 56, 112, 113, 114, 115, 45, 46, 47, 48, 49, 52, 114, 115, 116, 39, 46, 52, 53, 54, 55, 113,
    114, 115, 116, 117, 116, 117, 118, 36, 40, 41, 42, 46, 116, 117, 118, 119, 35, 36, 37, 38, 39,
    42, 118, 119, 120, 29, 36, 42, 43, 44, 45, 117, 118, 119, 120, 121, 120, 121, 122, 26, 30, 31,
    32, 36, 120, 121, 122, 123, 25, 26, 27, 28, 29, 32, 122, 123, 124, 19, 26, 32, 33, 34, 35, 121,
    122, 123, 124, 125, 124, 125, 126, 16, 20, 21, 22, 26, 124, 125, 126, 127, 128, 1, 2, 3, 4, 13,
    14, 15, 129, 6, 7, 8, 9, 13, 14, 15, 129, 130, 4, 16, 17, 18, 19, 22, 126, 127, 128, 129, 130,
    131, 9, 16, 22, 23, 24, 25, 125, 126, 127, 128, 129, 130, 131, 132, 15, 22, 32, 42, 52, 62, 72,
    86, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116,
    117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 10, 11,
    13, 14, 15, 16, 128, 129, 130, 131, 132, 133, 134,
];
///Positions of the row index of `L`.
pub static LROW_POS: [usize; 332] = [
    0, 6, 14, 139, 153, 159, 163, 164, 165, 166, 169, 154, 155, 156, 157, 160, 167, 170, 173, 140,
    141, 142, 143, 161, 168, 171, 174, 178, 175, 179, 183, 133, 145, 146, 147, 162, 176, 180, 184,
    188, 131, 134, 137, 138, 144, 148, 185, 189, 192, 121, 135, 149, 151, 152, 158, 181, 186, 190,
    193, 197, 194, 198, 202, 115, 123, 124, 125, 136, 195, 199, 203, 207, 113, 116, 119, 120, 122,
    126, 204, 208, 211, 103, 117, 127, 129, 130, 132, 200, 205, 209, 212, 216, 213, 217, 221, 97,
    105, 106, 107, 118, 214, 218, 222, 226, 95, 98, 101, 102, 104, 108, 223, 227, 230, 85, 99, 109,
    111, 112, 114, 219, 224, 228, 231, 235, 232, 236, 240, 79, 87, 88, 89, 100, 233, 237, 241, 245,
    77, 80, 83, 84, 86, 90, 242, 246, 249, 67, 81, 91, 93, 94, 96, 238, 243, 247, 250, 254, 251,
    255, 259, 61, 69, 70, 71, 82, 252, 256, 260, 264, 59, 62, 65, 66, 68, 72, 261, 265, 268, 49,
    63, 73, 75, 76, 78, 257, 262, 266, 269, 273, 270, 274, 278, 43, 51, 52, 53, 64, 271, 275, 279,
    283, 41, 44, 47, 48, 50, 54, 280, 284, 287, 31, 45, 55, 57, 58, 60, 276, 281, 285, 288, 292,
    289, 293, 297, 25, 33, 34, 35, 46, 290, 294, 298, 302, 306, 1, 2, 3, 4, 15, 18, 21, 311, 7, 8,
    9, 10, 16, 19, 22, 312, 317, 5, 26, 29, 30, 32, 36, 299, 303, 307, 313, 318, 322, 11, 27, 37,
    39, 40, 42, 295, 300, 304, 308, 314, 319, 323, 326, 23, 38, 56, 74, 92, 110, 128, 150, 172,
    177, 182, 187, 191, 196, 201, 206, 210, 215, 220, 225, 229, 234, 239, 244, 248, 253, 258, 263,
    267, 272, 277, 282, 286, 291, 296, 301, 305, 309, 315, 320, 324, 327, 329, 12, 13, 17, 20, 24,
    28, 310, 316, 321, 325, 328, 330, 331,
];
///Supernode end of each column of `L`.
pub static L_SNODE: [usize; 0] = [];
///Eliminated bound rows of `G`.
pub static BOUND_ROW: [usize; 142] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49,
    50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73,
    74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98,
    99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117,
    118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136,
    137, 138, 139, 140, 141, 142,
];
///Variable of each bound row.
pub static BOUND_COL: [usize; 142] = [
    3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13, 14, 14, 15, 15, 16,
    16, 17, 17, 18, 18, 19, 19, 20, 20, 21, 21, 22, 22, 23, 23, 24, 24, 25, 25, 26, 26, 27, 27, 28,
    28, 29, 29, 30, 30, 31, 31, 32, 32, 33, 33, 34, 34, 35, 35, 38, 38, 39, 39, 40, 40, 41, 41, 42,
    42, 43, 43, 44, 44, 45, 45, 46, 46, 47, 47, 48, 48, 49, 50, 51, 76, 77, 78, 52, 53, 54, 79, 80,
    81, 55, 56, 57, 82, 83, 84, 58, 59, 60, 85, 86, 87, 61, 62, 63, 88, 89, 90, 64, 65, 66, 91, 92,
    93, 67, 68, 69, 94, 95, 96, 70, 71, 72, 97, 98, 99, 73, 74, 75, 100, 101, 102,
];
///Entry of `G` of each bound row.
pub static BOUND_NZ: [usize; 142] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49,
    50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 73, 74,
    76, 77, 79, 80, 82, 83, 85, 86, 88, 89, 91, 92, 94, 95, 97, 98, 99, 124, 125, 126, 100, 101,
    102, 127, 128, 129, 103, 104, 105, 130, 131, 132, 106, 107, 108, 133, 134, 135, 109, 110, 111,
    136, 137, 138, 112, 113, 114, 139, 140, 141, 115, 116, 117, 142, 143, 144, 118, 119, 120, 145,
    146, 147, 121, 122, 123, 148, 149, 150,
];
///Column pointers of `P`.
pub static SUB_P_COLPTR: [usize; 104] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49,
    49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49,
    49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49,
    49, 49, 49, 49, 49, 49,
];
///Row indices of `P`.
pub static SUB_P_ROWVAL: [usize; 49] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48,
];
///Column pointers of `A`.
pub static SUB_A_COLPTR: [usize; 104] = [
    0, 2, 4, 8, 11, 13, 15, 19, 25, 27, 29, 33, 39, 41, 43, 47, 53, 55, 57, 61, 67, 69, 71, 75, 81,
    83, 85, 89, 95, 97, 99, 103, 109, 111, 113, 117, 123, 125, 127, 128, 131, 134, 137, 140, 143,
    146, 149, 152, 155, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172,
    173, 174, 175, 176, 177, 178, 179, 180, 181, 182, 183, 184, 185, 186, 187, 188, 189, 190, 191,
    192, 193, 194, 195, 196, 197, 198, 199, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210,
    211, 212,
];
///Row indices of `A`.
pub static SUB_A_ROWVAL: [usize; 212] = [
    0, 27, 1, 28, 0, 1, 2, 29, 0, 1, 2, 0, 3, 1, 4, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 3, 6, 4, 7, 5, 6,
    7, 8, 3, 4, 5, 6, 7, 8, 6, 9, 7, 10, 8, 9, 10, 11, 6, 7, 8, 9, 10, 11, 9, 12, 10, 13, 11, 12,
    13, 14, 9, 10, 11, 12, 13, 14, 12, 15, 13, 16, 14, 15, 16, 17, 12, 13, 14, 15, 16, 17, 15, 18,
    16, 19, 17, 18, 19, 20, 15, 16, 17, 18, 19, 20, 18, 21, 19, 22, 20, 21, 22, 23, 18, 19, 20, 21,
    22, 23, 21, 24, 22, 25, 23, 24, 25, 26, 21, 22, 23, 24, 25, 26, 24, 30, 25, 31, 26, 24, 25, 26,
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
    25, 26, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23,
    24, 25, 26,
];
///Stored position of each walk entry of `A`.
pub static SUB_A_SLOT: [usize; 212] = [
    11, 0, 4, 8, 19, 131, 158, 185, 13, 2, 5, 9, 20, 132, 159, 186, 15, 6, 10, 21, 133, 160, 187,
    25, 12, 16, 22, 33, 134, 161, 188, 27, 14, 17, 23, 34, 135, 162, 189, 29, 18, 24, 35, 136, 163,
    190, 39, 26, 30, 36, 47, 137, 164, 191, 41, 28, 31, 37, 48, 138, 165, 192, 43, 32, 38, 49, 139,
    166, 193, 53, 40, 44, 50, 61, 140, 167, 194, 55, 42, 45, 51, 62, 141, 168, 195, 57, 46, 52, 63,
    142, 169, 196, 67, 54, 58, 64, 75, 143, 170, 197, 69, 56, 59, 65, 76, 144, 171, 198, 71, 60,
    66, 77, 145, 172, 199, 81, 68, 72, 78, 89, 146, 173, 200, 83, 70, 73, 79, 90, 147, 174, 201,
    85, 74, 80, 91, 148, 175, 202, 95, 82, 86, 92, 103, 149, 176, 203, 97, 84, 87, 93, 104, 150,
    177, 204, 99, 88, 94, 105, 151, 178, 205, 109, 96, 100, 106, 117, 152, 179, 206, 111, 98, 101,
    107, 118, 153, 180, 207, 113, 102, 108, 119, 154, 181, 208, 123, 110, 114, 120, 128, 155, 182,
    209, 125, 112, 115, 121, 129, 156, 183, 210, 127, 116, 122, 130, 157, 184, 211, 1, 3, 7, 124,
    126,
];
///Column pointers of `G`.
pub static SUB_G_COLPTR: [usize; 104] = [
    0, 0, 0, 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30, 32, 34, 36, 38, 40, 42, 44,
    46, 48, 50, 52, 54, 56, 58, 60, 62, 64, 66, 66, 66, 68, 70, 73, 76, 79, 82, 85, 88, 91, 94, 97,
    98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116,
    117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135,
    136, 137, 138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149, 150, 151,
];
///Row indices of `G`.
pub static SUB_G_ROWVAL: [usize; 151] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49,
    50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 88, 72,
    73, 88, 74, 75, 88, 76, 77, 88, 78, 79, 88, 80, 81, 88, 82, 83, 88, 84, 85, 88, 86, 87, 88, 89,
    90, 91, 95, 96, 97, 101, 102, 103, 107, 108, 109, 113, 114, 115, 119, 120, 121, 125, 126, 127,
    131, 132, 133, 137, 138, 139, 92, 93, 94, 98, 99, 100, 104, 105, 106, 110, 111, 112, 116, 117,
    118, 122, 123, 124, 128, 129, 130, 134, 135, 136, 140, 141, 142,
];
///Stored position of each walk entry of `G`.
pub static SUB_G_SLOT: [usize; 151] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49,
    50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 73, 74,
    76, 77, 79, 80, 82, 83, 85, 86, 88, 89, 91, 92, 94, 95, 72, 75, 78, 81, 84, 87, 90, 93, 96, 97,
    98, 99, 124, 125, 126, 100, 101, 102, 127, 128, 129, 103, 104, 105, 130, 131, 132, 106, 107,
    108, 133, 134, 135, 109, 110, 111, 136, 137, 138, 112, 113, 114, 139, 140, 141, 115, 116, 117,
    142, 143, 144, 118, 119, 120, 145, 146, 147, 121, 122, 123, 148, 149, 150,
];
///Structural pattern of the transition matrix.
pub static PHI_PATTERN: [(usize, usize); 5] = [(0, 0), (0, 2), (1, 1), (1, 2), (2, 2)];
///Structural pattern of the control matrices.
pub static GAMMA_PATTERN: [(usize, usize); 3] = [(0, 0), (1, 0), (2, 0)];
/// Conic sizes of the subproblem.
pub const CONIC_DIMS: ConicDims = ConicDims {
    n: 103,
    p: 32,
    m: 143,
    l: 143,
    num_soc: 0,
    nnz_p: 49,
    nnz_a: 212,
    nnz_g: 151,
    nnz_kkt: 357,
    nnz_l: 332,
    nb: 142,
};
/// Sizes of the subproblem walk.
pub const SUB_DIMS: SubproblemDims = SubproblemDims {
    n: 103,
    p: 32,
    m: 143,
    l: 143,
    num_soc: 0,
    buffers: 0,
    c_len: 0,
    jx_len: 0,
    ju_len: 0,
};
/// The static KKT pattern.
pub static KKT: KktPattern<'static> = KktPattern {
    dims: CONIC_DIMS,
    soc: &SOC,
    perm: &PERM,
    iperm: &IPERM,
    etree: &ETREE,
    kkt_colptr: &KKT_COLPTR,
    kkt_rowval: &KKT_ROWVAL,
    p_map: &P_MAP,
    a_map: &A_MAP,
    g_map: &G_MAP,
    diag_map: &DIAG_MAP,
    soc_map: &SOC_MAP,
    l_colptr: &L_COLPTR,
    l_rowval: &L_ROWVAL,
    lrow_ptr: &LROW_PTR,
    lrow_col: &LROW_COL,
    lrow_pos: &LROW_POS,
    l_snode: &L_SNODE,
    bound_row: &BOUND_ROW,
    bound_col: &BOUND_COL,
    bound_nz: &BOUND_NZ,
};
/// The subproblem pattern.
pub static PATTERN: SubproblemPattern<'static> = SubproblemPattern {
    dims: SUB_DIMS,
    kkt: KktPattern {
        dims: CONIC_DIMS,
        soc: &SOC,
        perm: &PERM,
        iperm: &IPERM,
        etree: &ETREE,
        kkt_colptr: &KKT_COLPTR,
        kkt_rowval: &KKT_ROWVAL,
        p_map: &P_MAP,
        a_map: &A_MAP,
        g_map: &G_MAP,
        diag_map: &DIAG_MAP,
        soc_map: &SOC_MAP,
        l_colptr: &L_COLPTR,
        l_rowval: &L_ROWVAL,
        lrow_ptr: &LROW_PTR,
        lrow_col: &LROW_COL,
        lrow_pos: &LROW_POS,
        l_snode: &L_SNODE,
        bound_row: &BOUND_ROW,
        bound_col: &BOUND_COL,
        bound_nz: &BOUND_NZ,
    },
    p_colptr: &SUB_P_COLPTR,
    p_rowval: &SUB_P_ROWVAL,
    a_colptr: &SUB_A_COLPTR,
    a_rowval: &SUB_A_ROWVAL,
    a_slot: &SUB_A_SLOT,
    g_colptr: &SUB_G_COLPTR,
    g_rowval: &SUB_G_ROWVAL,
    g_slot: &SUB_G_SLOT,
};
/// The constraint layouts, in `model::CONSTRAINTS` order.
pub static CONSTRAINT_LAYOUTS: [ConstraintLayout<'static>; 0] = [];
const TIME: TimeLayout<Real> = match model::FINAL_TIME {
    model::FinalTime::Fixed(t) => TimeLayout::Fixed(t),
    model::FinalTime::Free { lower, upper, .. } => TimeLayout::Free {
        lower,
        upper: Some(upper),
    },
};
/// The subproblem layout.
pub static LAYOUT: Layout<'static, Real> = Layout {
    nx: NX,
    nu: NU,
    nodes: NODES,
    a_rows: &model::A_ROWS,
    a_cols: &model::A_COLS,
    b_rows: &model::B_ROWS,
    b_cols: &model::B_COLS,
    phi_pattern: &PHI_PATTERN,
    gamma_pattern: &GAMMA_PATTERN,
    state_lower: &model::STATE_LOWER,
    state_upper: &model::STATE_UPPER,
    control_lower: &model::CONTROL_LOWER,
    control_upper: &model::CONTROL_UPPER,
    initial: &model::INITIAL_STATE,
    final_: &model::FINAL_STATE,
    dilation: model::DILATION_BOUNDS,
    time: TIME,
    ctcs: &model::CTCS_STATES,
    objective_final: &model::OBJECTIVE_FINAL_STATE,
    objective_time: model::OBJECTIVE_TIME,
    constraints: &CONSTRAINT_LAYOUTS,
};
/// Workspace sizes.
pub const WORKSPACE: Workspace = Workspace {
    nx: NX,
    nu: NU,
    nodes: NODES,
    a_nnz: model::A_NNZ,
    b_nnz: model::B_NNZ,
    sub: SUB_DIMS,
    conic: CONIC_DIMS,
};
/// Floats of the SCvx workspace.
pub const WORK_LEN: usize = WORKSPACE.len();
/// Intervals.
pub const INTERVALS: usize = NODES - 1;
/// Bytes of one [`Solver`].
pub const SOLVER_BYTES: usize = core::mem::size_of::<Solver>();
#[allow(dead_code)]
trait AllFinite {
    fn all_finite(&self) -> bool;
}
impl AllFinite for Real {
    fn all_finite(&self) -> bool {
        Float::is_finite(*self)
    }
}
impl<T: AllFinite, const K: usize> AllFinite for [T; K] {
    fn all_finite(&self) -> bool {
        self.iter().all(AllFinite::all_finite)
    }
}
fn params_finite(p: &model::Params) -> bool {
    let _ = p;
    true
}
/// The model at a parameter set, as the SCvx runtime evaluates it.
pub struct Eval<'a>(pub &'a model::Params);
impl Dynamics<Real> for Eval<'_> {
    fn eval(
        &self,
        x: &[Real],
        u: &[Real],
        s: Real,
        f: &mut [Real],
        a: &mut [Real],
        b: &mut [Real],
        ds: &mut [Real],
    ) -> bool {
        let (Ok(x), Ok(u), Ok(f), Ok(a), Ok(b), Ok(ds)) = (
            <&[Real; NX]>::try_from(x),
            <&[Real; NU]>::try_from(u),
            <&mut [Real; NX]>::try_from(f),
            <&mut [Real; model::A_NNZ]>::try_from(a),
            <&mut [Real; model::B_NNZ]>::try_from(b),
            <&mut [Real; NX]>::try_from(ds),
        ) else {
            return false;
        };
        model::dynamics_jacobians(x, u, s, self.0, f, a, b, ds);
        true
    }
    fn variational(
        &self,
        t: &::solver_core::discretize::Terms<'_, Real>,
        v: &[Real],
        dv: &mut [Real],
    ) -> Result<(), ::solver_core::discretize::DiscretizeError> {
        let (Ok(v), Ok(f), Ok(a), Ok(b), Ok(ds), Ok(dv)) = (
            <&[Real; model::AUG_LEN]>::try_from(v),
            <&[Real; NX]>::try_from(t.f),
            <&[Real; model::A_NNZ]>::try_from(t.a),
            <&[Real; model::B_NNZ]>::try_from(t.b),
            <&[Real; NX]>::try_from(t.ds),
            <&mut [Real; model::AUG_LEN]>::try_from(dv),
        ) else {
            return Err(::solver_core::discretize::DiscretizeError::Length);
        };
        model::variational(v, f, a, b, ds, t.lm, t.lp, t.foh, dv);
        Ok(())
    }
}
impl Model<Real> for Eval<'_> {
    #[allow(unused_variables)]
    fn constraint(
        &self,
        index: usize,
        element: usize,
        x: &[Real],
        u: &[Real],
        c: &mut [Real],
        jx: &mut [Real],
        ju: &mut [Real],
    ) -> bool {
        let (Ok(x), Ok(u)) = (<&[Real; NX]>::try_from(x), <&[Real; NU]>::try_from(u)) else {
            return false;
        };
        false
    }
}
/// Default tolerance on the largest scaled nonlinear defect of a
/// converged trajectory.
pub const TOL_DEFECT: Real = 1e-4;
/// Smallest virtual-control tolerance (scaled 1-norm) when `Real`
/// is single precision, where the conic subproblems are solved to
/// about 1e-4.
pub const TOL_VIRTUAL_CONTROL_SINGLE: Real = 1e-4;
/// `Real` is single precision: the defaults switch to the conic
/// solver's single-precision settings.
const SINGLE: bool = core::mem::size_of::<Real>() == 4;
/// The settings of the model description as SCvx settings.
pub fn default_settings() -> scvx::Settings<Real> {
    let s = model::SETTINGS;
    let (conic, endgame_conic) = conic_settings(&s);
    scvx::Settings {
        hold: match s.discretization {
            model::Hold::Foh => scvx::Hold::Foh,
            model::Hold::Zoh => scvx::Hold::Zoh,
        },
        substeps: s.substeps,
        max_iterations: s.max_iterations,
        trust_region_weight: s.trust_region_weight,
        virtual_control_weight: s.virtual_control_weight,
        virtual_buffer_weight: s.virtual_buffer_weight,
        cost_weight: s.cost_weight,
        tol_trust_region: s.tol_trust_region,
        tol_virtual_control: if SINGLE {
            s.tol_virtual_control.max(TOL_VIRTUAL_CONTROL_SINGLE)
        } else {
            s.tol_virtual_control
        },
        tol_virtual_buffer: s.tol_virtual_buffer,
        tol_defect: TOL_DEFECT,
        ctcs_tolerance: s.ctcs_tolerance,
        trust_region_factor: s.trust_region_factor,
        max_weight_scaling: s.max_weight_scaling,
        adaptive: true,
        conic,
        endgame_step: s.endgame_step,
        endgame_conic,
        endgame_refine: s.endgame_refine,
    }
}
/// The conic settings of the subproblems and of the end-game ones.
fn conic_settings(
    s: &model::Settings,
) -> (
    ::solver_core::conic::Settings<Real>,
    ::solver_core::conic::Settings<Real>,
) {
    let (c, floor) = if SINGLE {
        let c = ::solver_core::conic::Settings {
            equilibrate_rhs: false,
            equilibrate_enable: s.equilibration,
            ..::solver_core::conic::Settings::single_precision()
        };
        let c = match s.refinement_tolerance {
            Some(t) => c.with_refinement_tolerance(t.max(c.iterative_refinement_reltol)),
            None => c,
        };
        (c, c.tol_gap_abs.max(c.tol_feas))
    } else {
        let c = ::solver_core::conic::Settings {
            equilibrate_enable: s.equilibration,
            iterative_refinement_enable: s.refinement,
            ..::solver_core::conic::Settings::default()
        };
        let c = match s.refinement_tolerance {
            Some(t) => c.with_refinement_tolerance(t),
            None => c,
        };
        (c, 0.0)
    };
    let tolerance = |t: Option<Real>, otherwise| match t {
        Some(t) => c.with_tolerance(t.max(floor)),
        None => otherwise,
    };
    let main = tolerance(s.subproblem_tolerance, c);
    (main, tolerance(s.endgame_tolerance, main))
}
/// The SCvx solver with all of its storage ([`SOLVER_BYTES`] bytes;
/// place it in a `static` or on the heap on a small stack).
///
/// Every `solve` starts from the stored trajectory: the guess of the
/// problem description after [`Solver::new`] or [`Solver::reset_guess`],
/// the previous solution otherwise (warm start).
pub struct Solver {
    /// Runtime parameters.
    pub params: model::Params,
    /// SCvx settings.
    pub settings: scvx::Settings<Real>,
    x: [Real; NODES * NX],
    u: [Real; NODES * NU],
    s: [Real; INTERVALS],
    initial: [Real; NX],
    final_: [Real; NX],
    work: [Real; WORK_LEN],
}
impl Default for Solver {
    fn default() -> Self {
        Self::new()
    }
}
impl Solver {
    /// A solver with the default parameters, settings and guess.
    pub fn new() -> Self {
        let mut s = Solver {
            params: model::Params::DEFAULT,
            settings: default_settings(),
            x: [0.0; NODES * NX],
            u: [0.0; NODES * NU],
            s: [0.0; INTERVALS],
            initial: [0.0; NX],
            final_: [0.0; NX],
            work: [0.0; WORK_LEN],
        };
        for i in 0..NX {
            s.initial[i] = model::INITIAL_STATE[i].unwrap_or(0.0);
            s.final_[i] = model::FINAL_STATE[i].unwrap_or(0.0);
        }
        s.reset_guess();
        s
    }
    /// Restores the guess of the problem description (cold start).
    pub fn reset_guess(&mut self) {
        for k in 0..NODES {
            self.x[k * NX..(k + 1) * NX].copy_from_slice(&model::STATE_GUESS[k]);
            self.u[k * NU..(k + 1) * NU].copy_from_slice(&model::CONTROL_GUESS[k]);
        }
        for i in 0..NX {
            if model::INITIAL_STATE[i].is_some() {
                self.x[i] = self.initial[i];
            }
            if model::FINAL_STATE[i].is_some() {
                self.x[(NODES - 1) * NX + i] = self.final_[i];
            }
        }
        let tf = match model::FINAL_TIME {
            model::FinalTime::Fixed(t) => t,
            model::FinalTime::Free { guess, .. } => guess,
        };
        self.s = [tf; INTERVALS];
    }
    /// Sets the values of the fixed initial state components (free
    /// components are ignored).
    pub fn set_initial_state(&mut self, x0: &[Real; NX]) {
        self.initial = *x0;
    }
    /// Sets the values of the fixed final state components.
    pub fn set_final_state(&mut self, xf: &[Real; NX]) {
        self.final_ = *xf;
    }
    /// Sets the trajectory the next solve starts from; the dilation
    /// of every interval is the final time `tf`.
    pub fn set_guess(&mut self, x: &[[Real; NX]; NODES], u: &[[Real; NU]; NODES], tf: Real) {
        for k in 0..NODES {
            self.x[k * NX..(k + 1) * NX].copy_from_slice(&x[k]);
            self.u[k * NU..(k + 1) * NU].copy_from_slice(&u[k]);
        }
        self.s = [tf; INTERVALS];
    }
    /// Runs SCvx from the stored trajectory.
    pub fn solve<O: Observer<Real>>(&mut self, observer: &mut O) -> Summary<Real> {
        if !params_finite(&self.params) {
            return Summary {
                status: scvx::Status::InvalidInput,
                iterations: 0,
                objective: 0.0,
                final_time: 0.0,
                max_virtual_control: 0.0,
                max_violation: 0.0,
            };
        }
        let eval = Eval(&self.params);
        scvx::solve(
            &LAYOUT,
            &PATTERN,
            &eval,
            &self.settings,
            Buffers {
                x: &mut self.x,
                u: &mut self.u,
                s: &mut self.s,
                initial: &self.initial,
                final_: &self.final_,
                work: &mut self.work,
            },
            observer,
        )
    }
    /// States of node `k`.
    pub fn state(&self, k: usize) -> Option<&[Real]> {
        self.x.get(k * NX..(k + 1) * NX)
    }
    /// Controls of node `k`.
    pub fn control(&self, k: usize) -> Option<&[Real]> {
        self.u.get(k * NU..(k + 1) * NU)
    }
    /// All states, node-major.
    pub fn states(&self) -> &[Real; NODES * NX] {
        &self.x
    }
    /// All controls, node-major.
    pub fn controls(&self) -> &[Real; NODES * NU] {
        &self.u
    }
    /// Time dilation of each interval.
    pub fn dilations(&self) -> &[Real; INTERVALS] {
        &self.s
    }
    /// Final time of the stored trajectory.
    pub fn final_time(&self) -> Real {
        self.s.iter().sum::<Real>() / (INTERVALS as Real)
    }
}
