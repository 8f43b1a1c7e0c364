//!The SCvx solver of `dubins_car`: subproblem layout, conic KKT pattern and the [`Solver`] with all its storage.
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
pub static PERM: [usize; 153] = [
    95, 67, 24, 96, 68, 102, 74, 25, 28, 101, 73, 129, 52, 99, 71, 30, 100, 72, 31, 34, 105, 77,
    133, 103, 75, 36, 104, 76, 37, 40, 143, 42, 107, 79, 144, 43, 108, 80, 46, 109, 81, 44, 137,
    47, 54, 135, 136, 38, 53, 41, 131, 132, 32, 35, 97, 69, 125, 51, 234, 110, 82, 236, 45, 106,
    78, 235, 39, 33, 233, 232, 90, 62, 142, 3, 230, 231, 9, 15, 21, 27, 91, 63, 18, 92, 64, 98, 70,
    19, 22, 93, 65, 121, 50, 87, 59, 12, 88, 60, 94, 66, 13, 16, 89, 61, 117, 6, 7, 10, 85, 57,
    141, 83, 55, 86, 58, 139, 0, 84, 56, 140, 1, 4, 2, 5, 48, 113, 111, 112, 11, 49, 8, 115, 116,
    14, 17, 119, 120, 114, 122, 118, 20, 23, 26, 123, 124, 126, 127, 128, 130, 134, 138, 229, 29,
];
///Inverse KKT permutation.
pub static IPERM: [usize; 293] = [
    116, 120, 122, 73, 121, 123, 105, 106, 130, 76, 107, 128, 95, 100, 133, 77, 101, 134, 82, 87,
    140, 78, 88, 141, 2, 7, 142, 79, 8, 152, 15, 18, 52, 67, 19, 53, 25, 28, 47, 66, 29, 49, 31,
    35, 41, 62, 38, 43, 124, 129, 92, 57, 12, 48, 44, 112, 118, 109, 114, 94, 97, 103, 71, 81, 84,
    90, 99, 1, 4, 55, 86, 14, 17, 10, 6, 24, 27, 21, 64, 33, 37, 40, 60, 111, 117, 108, 113, 93,
    96, 102, 70, 80, 83, 89, 98, 0, 3, 54, 85, 13, 16, 9, 5, 23, 26, 20, 63, 32, 36, 39, 59, 126,
    127, 125, 137, 131, 132, 104, 139, 135, 136, 91, 138, 143, 144, 56, 145, 146, 147, 11, 148, 50,
    51, 22, 149, 45, 46, 42, 150, 115, 119, 110, 72, 30, 34, NO_PARENT, NO_PARENT, NO_PARENT,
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
    NO_PARENT, 151, 74, 75, 69, 68, 58, 65, 61, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
];
///Elimination tree.
pub static ETREE: [usize; 153] = [
    143, 143, 143, 144, 144, 148, 148, 144, 143, 11, 11, 12, 52, 146, 146, 50, 147, 147, 51, 50,
    22, 22, 47, 50, 50, 45, 51, 51, 46, 45, 31, 45, 45, 45, 35, 46, 46, 46, 45, 42, 42, 42, 43, 44,
    45, 46, 47, 48, 49, 50, 51, 52, 53, 142, 56, 56, 57, 140, 67, 150, 150, 62, 66, 149, 149, 66,
    67, 79, 78, 77, 139, 139, 73, 74, 76, 76, 77, 78, 79, 137, 135, 135, 135, 136, 136, 145, 145,
    136, 135, 91, 91, 92, 133, 131, 131, 131, 132, 132, 138, 138, 132, 131, 104, 104, 128, 126,
    127, 126, 125, 125, 122, 126, 126, 137, 137, 116, 126, 127, 127, 120, 127, 126, 125, 125, 125,
    126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136, 137, 138, 139, 140, 141, 142, 143, 144,
    145, 146, 147, 148, 149, 150, 151, 152, NO_PARENT,
];
///KKT column pointers.
pub static KKT_COLPTR: [usize; 154] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 14, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 28, 29, 30,
    31, 32, 33, 34, 35, 36, 38, 39, 40, 41, 43, 44, 45, 46, 47, 48, 49, 53, 55, 57, 66, 75, 80, 82,
    87, 96, 105, 110, 115, 116, 117, 120, 122, 123, 124, 125, 126, 128, 129, 130, 131, 134, 137,
    138, 139, 140, 141, 142, 144, 146, 147, 150, 153, 156, 159, 160, 161, 162, 163, 164, 165, 166,
    167, 168, 169, 170, 173, 175, 176, 177, 178, 179, 180, 181, 182, 183, 184, 185, 186, 189, 190,
    191, 192, 193, 194, 195, 196, 197, 198, 199, 200, 202, 203, 204, 205, 207, 208, 210, 211, 212,
    218, 228, 238, 243, 245, 248, 258, 268, 271, 276, 286, 296, 309, 321, 334, 337, 343, 346, 356,
    366, 378, 388, 398, 410, 423, 436, 444, 453,
];
///KKT row indices.
pub static KKT_ROWVAL: [usize; 453] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 9, 10, 11, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 20,
    21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 30, 31, 32, 33, 34, 34, 35, 36, 37, 38, 39, 40, 41, 39,
    40, 41, 42, 42, 43, 42, 44, 25, 29, 31, 32, 33, 38, 43, 44, 45, 28, 29, 35, 36, 37, 38, 43, 44,
    46, 22, 42, 45, 46, 47, 22, 48, 22, 42, 45, 46, 49, 15, 19, 23, 24, 25, 29, 48, 49, 50, 18, 19,
    26, 27, 28, 29, 48, 49, 51, 11, 22, 50, 51, 52, 11, 22, 50, 51, 53, 54, 55, 54, 55, 56, 56, 57,
    58, 59, 60, 61, 61, 62, 63, 64, 65, 61, 65, 66, 58, 65, 67, 68, 69, 70, 71, 72, 72, 73, 73, 74,
    75, 74, 75, 76, 69, 75, 77, 68, 69, 78, 58, 68, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90,
    89, 90, 91, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 102, 103, 104, 105, 106,
    107, 108, 109, 110, 111, 112, 113, 114, 115, 115, 116, 117, 118, 119, 119, 120, 121, 110, 122,
    123, 124, 108, 109, 122, 123, 124, 125, 105, 107, 111, 112, 116, 121, 122, 123, 124, 126, 106,
    107, 117, 118, 120, 121, 122, 123, 124, 127, 104, 125, 126, 127, 128, 104, 129, 104, 125, 130,
    93, 94, 95, 101, 105, 107, 128, 129, 130, 131, 96, 97, 100, 101, 106, 107, 128, 129, 130, 132,
    91, 104, 133, 91, 104, 131, 132, 134, 80, 81, 82, 88, 92, 95, 101, 133, 134, 135, 83, 84, 87,
    88, 92, 100, 101, 133, 134, 136, 73, 76, 107, 113, 114, 116, 120, 121, 122, 123, 124, 128, 137,
    77, 78, 88, 92, 95, 98, 99, 100, 101, 133, 134, 138, 70, 71, 76, 77, 101, 105, 106, 107, 128,
    129, 130, 134, 139, 56, 91, 140, 56, 91, 135, 136, 138, 141, 11, 56, 142, 0, 1, 2, 8, 57, 82,
    88, 140, 141, 143, 3, 4, 7, 8, 57, 87, 88, 140, 141, 144, 8, 57, 78, 79, 82, 85, 86, 87, 88,
    140, 141, 145, 2, 8, 12, 13, 14, 15, 19, 53, 142, 146, 7, 8, 12, 16, 17, 18, 19, 53, 142, 147,
    2, 5, 6, 7, 8, 12, 19, 53, 67, 79, 142, 148, 15, 18, 19, 29, 48, 49, 52, 53, 63, 64, 66, 67,
    149, 25, 28, 29, 38, 43, 44, 47, 49, 59, 60, 62, 66, 150, 12, 44, 48, 57, 92, 124, 129, 151,
    11, 56, 143, 144, 145, 146, 147, 148, 152,
];
///KKT slots of `P`.
pub static P_MAP: [usize; 55] = [
    201, 206, 209, 143, 207, 210, 189, 190, 247, 149, 191, 242, 177, 182, 270, 152, 183, 275, 161,
    166, 336, 155, 167, 342, 2, 7, 345, 158, 8, 452, 18, 21, 109, 136, 22, 114, 30, 33, 79, 133,
    34, 86, 37, 42, 48, 127, 45, 54, 211, 244, 174, 121, 15, 81, 56,
];
///KKT slots of `A`.
pub static A_MAP: [usize; 279] = [
    222, 301, 200, 232, 302, 205, 224, 234, 214, 304, 208, 296, 142, 223, 233, 303, 225, 235, 215,
    305, 218, 252, 326, 228, 262, 327, 246, 256, 266, 245, 331, 297, 323, 219, 229, 298, 253, 263,
    328, 240, 241, 239, 307, 254, 264, 238, 329, 250, 281, 313, 260, 291, 316, 269, 283, 293, 268,
    318, 324, 309, 251, 261, 325, 282, 292, 317, 273, 274, 272, 332, 284, 294, 271, 319, 278, 351,
    370, 288, 361, 373, 335, 353, 363, 334, 375, 310, 368, 279, 289, 311, 352, 362, 374, 339, 340,
    338, 341, 354, 364, 337, 376, 348, 378, 398, 358, 388, 401, 344, 386, 396, 343, 408, 369, 407,
    349, 359, 366, 379, 389, 402, 446, 447, 445, 448, 449, 450, 444, 451, 383, 87, 410, 393, 96,
    411, 105, 107, 108, 106, 416, 406, 421, 384, 394, 404, 88, 97, 412, 385, 395, 110, 405, 112,
    113, 111, 417, 91, 57, 423, 100, 66, 424, 75, 77, 78, 76, 429, 420, 434, 92, 101, 413, 58, 67,
    425, 94, 103, 82, 415, 84, 85, 83, 430, 59, 36, 68, 41, 51, 433, 62, 71, 426, 63, 72, 53, 427,
    226, 236, 216, 306, 255, 265, 243, 330, 280, 290, 173, 312, 350, 360, 120, 367, 380, 390, 14,
    403, 93, 102, 80, 414, 64, 73, 55, 428, 221, 231, 213, 300, 249, 259, 187, 322, 277, 287, 171,
    315, 347, 357, 118, 372, 382, 392, 12, 400, 90, 99, 26, 419, 61, 70, 50, 432, 220, 230, 212,
    299, 248, 258, 186, 321, 276, 286, 170, 314, 346, 356, 117, 371, 381, 391, 11, 399, 89, 98, 25,
    418, 60, 69, 49, 431,
];
///KKT slots of `G`.
pub static G_MAP: [usize; 161] = [
    144, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, 147, 148, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, 151, 150, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, 154,
    153, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, 157, 156, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, 134, 135, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, 132,
    131, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, 126, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, 441, NO_PARENT, NO_PARENT, 442,
    NO_PARENT, NO_PARENT, 440, NO_PARENT, NO_PARENT, 439, NO_PARENT, NO_PARENT, 436, NO_PARENT,
    NO_PARENT, 438, NO_PARENT, NO_PARENT, 437, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
];
///KKT slots of the diagonal.
pub static DIAG_MAP: [usize; 293] = [
    201, 206, 209, 143, 207, 210, 189, 190, 247, 149, 191, 242, 177, 182, 270, 152, 183, 275, 161,
    166, 336, 155, 167, 342, 2, 7, 345, 158, 8, 452, 18, 21, 109, 136, 22, 114, 30, 33, 79, 133,
    34, 86, 37, 42, 48, 127, 45, 54, 211, 244, 174, 121, 15, 81, 56, 196, 203, 193, 198, 176, 179,
    185, 140, 160, 163, 169, 181, 1, 4, 116, 165, 17, 20, 10, 6, 29, 32, 24, 129, 39, 44, 47, 124,
    195, 202, 192, 197, 175, 178, 184, 139, 159, 162, 168, 180, 0, 3, 115, 164, 16, 19, 9, 5, 28,
    31, 23, 128, 38, 43, 46, 123, 227, 237, 217, 308, 257, 267, 188, 333, 285, 295, 172, 320, 355,
    365, 119, 377, 387, 397, 13, 409, 95, 104, 27, 422, 65, 74, 52, 435, 199, 204, 194, 141, 35,
    40, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, 443, 145, 146, 138, 137, 122, 130, 125, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
    NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT, NO_PARENT,
];
///KKT slots of the cone blocks.
pub static SOC_MAP: [usize; 0] = [];
///Column pointers of `L`.
pub static L_COLPTR: [usize; 154] = [
    0, 1, 2, 5, 6, 7, 8, 9, 12, 18, 19, 20, 25, 33, 34, 35, 38, 39, 40, 43, 49, 50, 51, 56, 57, 58,
    61, 62, 63, 66, 72, 73, 74, 75, 76, 77, 78, 79, 80, 83, 84, 85, 86, 90, 96, 102, 110, 117, 126,
    134, 141, 150, 158, 167, 175, 176, 177, 182, 190, 192, 193, 194, 196, 198, 199, 200, 202, 205,
    209, 211, 213, 214, 215, 216, 218, 220, 222, 225, 229, 234, 241, 242, 243, 246, 247, 248, 249,
    250, 253, 259, 260, 261, 266, 274, 275, 276, 279, 280, 281, 282, 283, 286, 292, 293, 294, 299,
    302, 305, 311, 312, 313, 314, 315, 316, 317, 318, 319, 321, 322, 323, 324, 326, 329, 333, 337,
    342, 348, 356, 363, 372, 380, 387, 396, 404, 413, 421, 431, 440, 451, 461, 470, 480, 489, 499,
    508, 516, 523, 529, 534, 538, 541, 543, 544, 544,
];
///Row indices of `L`.
pub static L_ROWVAL: [usize; 544] = [
    143, 143, 143, 146, 148, 144, 144, 148, 148, 144, 147, 148, 143, 144, 145, 146, 147, 148, 11,
    11, 12, 52, 53, 142, 152, 52, 53, 142, 146, 147, 148, 151, 152, 146, 146, 50, 146, 149, 147,
    147, 51, 147, 149, 50, 51, 146, 147, 148, 149, 22, 22, 47, 48, 49, 52, 53, 50, 50, 45, 50, 150,
    51, 51, 46, 51, 150, 45, 46, 50, 51, 149, 150, 31, 45, 45, 45, 35, 46, 46, 46, 45, 46, 150, 42,
    42, 42, 43, 44, 47, 49, 44, 45, 46, 47, 49, 150, 45, 46, 47, 49, 150, 151, 46, 47, 49, 50, 51,
    149, 150, 151, 47, 49, 50, 51, 149, 150, 151, 48, 49, 50, 51, 52, 53, 149, 150, 151, 49, 50,
    51, 52, 53, 149, 150, 151, 50, 51, 52, 53, 149, 150, 151, 51, 52, 53, 146, 147, 148, 149, 150,
    151, 52, 53, 146, 147, 148, 149, 150, 151, 53, 142, 146, 147, 148, 149, 150, 151, 152, 142,
    146, 147, 148, 149, 150, 151, 152, 56, 56, 57, 140, 141, 142, 152, 140, 141, 142, 143, 144,
    145, 151, 152, 67, 79, 150, 150, 62, 66, 66, 150, 149, 149, 66, 67, 67, 149, 150, 79, 148, 149,
    150, 78, 79, 77, 78, 139, 139, 73, 74, 137, 76, 137, 76, 77, 77, 137, 139, 78, 137, 138, 139,
    79, 137, 138, 139, 145, 137, 138, 139, 145, 148, 149, 150, 135, 135, 135, 143, 145, 136, 136,
    145, 145, 136, 144, 145, 135, 136, 138, 143, 144, 145, 91, 91, 92, 133, 134, 140, 141, 133,
    134, 135, 136, 138, 140, 141, 151, 131, 131, 131, 135, 138, 132, 132, 138, 138, 132, 136, 138,
    131, 132, 135, 136, 138, 139, 104, 104, 128, 129, 130, 133, 134, 126, 131, 139, 127, 132, 139,
    126, 127, 131, 132, 137, 139, 125, 125, 122, 126, 126, 137, 137, 116, 126, 137, 127, 127, 120,
    127, 137, 126, 127, 137, 125, 126, 127, 137, 125, 126, 127, 137, 125, 126, 127, 137, 151, 126,
    127, 128, 130, 137, 151, 127, 128, 130, 131, 132, 137, 139, 151, 128, 130, 131, 132, 137, 139,
    151, 129, 130, 131, 132, 133, 134, 137, 139, 151, 130, 131, 132, 133, 134, 137, 139, 151, 131,
    132, 133, 134, 137, 139, 151, 132, 133, 134, 135, 136, 137, 138, 139, 151, 133, 134, 135, 136,
    137, 138, 139, 151, 134, 135, 136, 137, 138, 139, 140, 141, 151, 135, 136, 137, 138, 139, 140,
    141, 151, 136, 137, 138, 139, 140, 141, 143, 144, 145, 151, 137, 138, 139, 140, 141, 143, 144,
    145, 151, 138, 139, 140, 141, 143, 144, 145, 148, 149, 150, 151, 139, 140, 141, 143, 144, 145,
    148, 149, 150, 151, 140, 141, 143, 144, 145, 148, 149, 150, 151, 141, 142, 143, 144, 145, 148,
    149, 150, 151, 152, 142, 143, 144, 145, 148, 149, 150, 151, 152, 143, 144, 145, 146, 147, 148,
    149, 150, 151, 152, 144, 145, 146, 147, 148, 149, 150, 151, 152, 145, 146, 147, 148, 149, 150,
    151, 152, 146, 147, 148, 149, 150, 151, 152, 147, 148, 149, 150, 151, 152, 148, 149, 150, 151,
    152, 149, 150, 151, 152, 150, 151, 152, 151, 152, 152,
];
///Row pointers of the row index of `L`.
pub static LROW_PTR: [usize; 154] = [
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 5, 5, 5, 5, 5, 5, 5, 5, 5,
    6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 10, 11, 13, 21, 30, 36, 38, 46, 57, 69, 77, 86, 86, 86, 88,
    89, 89, 89, 89, 89, 90, 90, 90, 90, 93, 96, 96, 96, 96, 96, 96, 97, 98, 98, 100, 103, 106, 110,
    110, 110, 110, 110, 110, 110, 110, 110, 110, 110, 110, 112, 113, 113, 113, 113, 113, 113, 113,
    113, 113, 113, 113, 113, 115, 115, 115, 115, 115, 115, 115, 115, 115, 115, 115, 115, 116, 116,
    116, 116, 117, 117, 118, 118, 118, 123, 133, 144, 148, 150, 156, 167, 179, 187, 196, 207, 219,
    246, 263, 286, 297, 309, 317, 332, 348, 367, 382, 398, 422, 452, 486, 526, 544,
];
///Columns of the row index of `L`.
pub static LROW_COL: [usize; 544] = [
    9, 10, 11, 20, 21, 30, 34, 39, 40, 41, 42, 42, 43, 25, 29, 31, 32, 33, 38, 43, 44, 28, 29, 35,
    36, 37, 38, 43, 44, 45, 22, 42, 43, 44, 45, 46, 22, 47, 22, 42, 43, 44, 45, 46, 47, 48, 15, 19,
    23, 24, 25, 29, 45, 46, 47, 48, 49, 18, 19, 26, 27, 28, 29, 45, 46, 47, 48, 49, 50, 11, 12, 22,
    47, 48, 49, 50, 51, 11, 12, 22, 47, 48, 49, 50, 51, 52, 54, 55, 56, 61, 61, 62, 65, 58, 65, 66,
    72, 73, 74, 75, 69, 75, 76, 68, 69, 77, 58, 67, 68, 78, 89, 90, 91, 102, 103, 115, 119, 110,
    108, 109, 122, 123, 124, 105, 107, 111, 112, 116, 121, 122, 123, 124, 125, 106, 107, 117, 118,
    120, 121, 122, 123, 124, 125, 126, 104, 125, 126, 127, 104, 128, 104, 125, 126, 127, 128, 129,
    93, 94, 95, 101, 105, 107, 126, 127, 128, 129, 130, 96, 97, 100, 101, 106, 107, 126, 127, 128,
    129, 130, 131, 91, 92, 104, 128, 129, 130, 131, 132, 91, 92, 104, 128, 129, 130, 131, 132, 133,
    80, 81, 82, 88, 92, 95, 101, 131, 132, 133, 134, 83, 84, 87, 88, 92, 100, 101, 131, 132, 133,
    134, 135, 73, 74, 76, 77, 78, 79, 107, 113, 114, 116, 120, 121, 122, 123, 124, 125, 126, 127,
    128, 129, 130, 131, 132, 133, 134, 135, 136, 77, 78, 79, 88, 92, 95, 98, 99, 100, 101, 131,
    132, 133, 134, 135, 136, 137, 70, 71, 76, 77, 78, 79, 101, 105, 106, 107, 126, 127, 128, 129,
    130, 131, 132, 133, 134, 135, 136, 137, 138, 56, 57, 91, 92, 133, 134, 135, 136, 137, 138, 139,
    56, 57, 91, 92, 133, 134, 135, 136, 137, 138, 139, 140, 11, 12, 52, 53, 56, 57, 140, 141, 0, 1,
    2, 8, 57, 82, 88, 135, 136, 137, 138, 139, 140, 141, 142, 3, 4, 7, 8, 57, 87, 88, 135, 136,
    137, 138, 139, 140, 141, 142, 143, 8, 57, 78, 79, 82, 85, 86, 87, 88, 135, 136, 137, 138, 139,
    140, 141, 142, 143, 144, 2, 8, 12, 13, 14, 15, 19, 50, 51, 52, 53, 142, 143, 144, 145, 7, 8,
    12, 16, 17, 18, 19, 50, 51, 52, 53, 142, 143, 144, 145, 146, 2, 5, 6, 7, 8, 12, 19, 50, 51, 52,
    53, 67, 79, 137, 138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 15, 18, 19, 29, 45, 46, 47,
    48, 49, 50, 51, 52, 53, 63, 64, 66, 67, 79, 137, 138, 139, 140, 141, 142, 143, 144, 145, 146,
    147, 148, 25, 28, 29, 38, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 59, 60, 62, 66, 67, 79,
    137, 138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149, 12, 44, 45, 46, 47, 48, 49,
    50, 51, 52, 53, 57, 92, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136, 137,
    138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149, 150, 11, 12, 52, 53, 56, 57, 140,
    141, 142, 143, 144, 145, 146, 147, 148, 149, 150, 151,
];
///Positions of the row index of `L`.
pub static LROW_POS: [usize; 544] = [
    18, 19, 20, 49, 50, 72, 76, 83, 84, 85, 86, 87, 90, 58, 66, 73, 74, 75, 80, 91, 96, 63, 67, 77,
    78, 79, 81, 92, 97, 102, 51, 88, 93, 98, 103, 110, 52, 117, 53, 89, 94, 99, 104, 111, 118, 126,
    35, 43, 56, 57, 59, 68, 105, 112, 119, 127, 134, 40, 44, 61, 62, 64, 69, 106, 113, 120, 128,
    135, 141, 21, 25, 54, 121, 129, 136, 142, 150, 22, 26, 55, 122, 130, 137, 143, 151, 158, 175,
    176, 177, 194, 195, 196, 200, 190, 201, 202, 215, 216, 218, 220, 211, 221, 222, 209, 212, 225,
    191, 205, 210, 229, 259, 260, 261, 292, 293, 318, 323, 313, 311, 312, 329, 333, 337, 299, 305,
    314, 315, 319, 326, 330, 334, 338, 342, 302, 306, 321, 322, 324, 327, 331, 335, 339, 343, 348,
    294, 344, 349, 356, 295, 363, 296, 345, 350, 357, 364, 372, 274, 275, 276, 286, 300, 307, 351,
    358, 365, 373, 380, 279, 280, 283, 287, 303, 308, 352, 359, 366, 374, 381, 387, 262, 266, 297,
    367, 375, 382, 388, 396, 263, 267, 298, 368, 376, 383, 389, 397, 404, 241, 242, 243, 253, 268,
    277, 288, 390, 398, 405, 413, 246, 247, 250, 254, 269, 284, 289, 391, 399, 406, 414, 421, 217,
    219, 223, 226, 230, 234, 309, 316, 317, 320, 325, 328, 332, 336, 340, 346, 353, 360, 369, 377,
    384, 392, 400, 407, 415, 422, 431, 227, 231, 235, 255, 270, 278, 281, 282, 285, 290, 393, 401,
    408, 416, 423, 432, 440, 213, 214, 224, 228, 232, 236, 291, 301, 304, 310, 354, 361, 370, 378,
    385, 394, 402, 409, 417, 424, 433, 441, 451, 178, 182, 264, 271, 410, 418, 425, 434, 442, 452,
    461, 179, 183, 265, 272, 411, 419, 426, 435, 443, 453, 462, 470, 23, 27, 159, 167, 180, 184,
    471, 480, 0, 1, 2, 12, 185, 244, 256, 427, 436, 444, 454, 463, 472, 481, 489, 5, 6, 9, 13, 186,
    251, 257, 428, 437, 445, 455, 464, 473, 482, 490, 499, 14, 187, 233, 237, 245, 248, 249, 252,
    258, 429, 438, 446, 456, 465, 474, 483, 491, 500, 508, 3, 15, 28, 33, 34, 36, 45, 144, 152,
    160, 168, 492, 501, 509, 516, 10, 16, 29, 38, 39, 41, 46, 145, 153, 161, 169, 493, 502, 510,
    517, 523, 4, 7, 8, 11, 17, 30, 47, 146, 154, 162, 170, 206, 238, 447, 457, 466, 475, 484, 494,
    503, 511, 518, 524, 529, 37, 42, 48, 70, 107, 114, 123, 131, 138, 147, 155, 163, 171, 198, 199,
    203, 207, 239, 448, 458, 467, 476, 485, 495, 504, 512, 519, 525, 530, 534, 60, 65, 71, 82, 95,
    100, 108, 115, 124, 132, 139, 148, 156, 164, 172, 192, 193, 197, 204, 208, 240, 449, 459, 468,
    477, 486, 496, 505, 513, 520, 526, 531, 535, 538, 31, 101, 109, 116, 125, 133, 140, 149, 157,
    165, 173, 188, 273, 341, 347, 355, 362, 371, 379, 386, 395, 403, 412, 420, 430, 439, 450, 460,
    469, 478, 487, 497, 506, 514, 521, 527, 532, 536, 539, 541, 24, 32, 166, 174, 181, 189, 479,
    488, 498, 507, 515, 522, 528, 533, 537, 540, 542, 543,
];
///Supernode end of each column of `L`.
pub static L_SNODE: [usize; 0] = [];
///Eliminated bound rows of `G`.
pub static BOUND_ROW: [usize; 140] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49,
    50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73,
    74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103,
    104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122,
    123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136, 137, 138, 139, 140, 141,
    142, 143, 144, 145, 146, 147,
];
///Variable of each bound row.
pub static BOUND_COL: [usize; 140] = [
    4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 10, 10, 11, 11, 12, 12, 13, 13, 14, 14, 16, 16, 17, 17, 18, 18,
    19, 19, 20, 20, 22, 22, 23, 23, 24, 24, 25, 25, 26, 26, 28, 28, 29, 29, 30, 30, 31, 31, 32, 32,
    34, 34, 35, 35, 36, 36, 37, 37, 38, 38, 40, 40, 41, 41, 44, 44, 46, 46, 47, 47, 48, 48, 49, 49,
    50, 50, 51, 51, 52, 52, 53, 53, 54, 54, 55, 56, 57, 58, 83, 84, 85, 86, 59, 60, 61, 62, 87, 88,
    89, 90, 63, 64, 65, 66, 91, 92, 93, 94, 67, 68, 69, 70, 95, 96, 97, 98, 71, 72, 73, 74, 99,
    100, 101, 102, 75, 76, 77, 78, 103, 104, 105, 106, 79, 80, 81, 82, 107, 108, 109, 110,
];
///Entry of `G` of each bound row.
pub static BOUND_NZ: [usize; 140] = [
    1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 25, 26, 27, 28, 29, 30,
    31, 32, 33, 34, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58,
    61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 73, 74, 75, 76, 77, 78, 80, 81, 82, 83, 84, 85, 87, 88,
    90, 91, 93, 94, 96, 97, 99, 100, 102, 103, 105, 106, 107, 108, 133, 134, 135, 136, 109, 110,
    111, 112, 137, 138, 139, 140, 113, 114, 115, 116, 141, 142, 143, 144, 117, 118, 119, 120, 145,
    146, 147, 148, 121, 122, 123, 124, 149, 150, 151, 152, 125, 126, 127, 128, 153, 154, 155, 156,
    129, 130, 131, 132, 157, 158, 159, 160,
];
///Column pointers of `P`.
pub static SUB_P_COLPTR: [usize; 112] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49,
    50, 51, 52, 53, 54, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55,
    55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55,
    55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55,
];
///Row indices of `P`.
pub static SUB_P_ROWVAL: [usize; 55] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
    26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49,
    50, 51, 52, 53, 54,
];
///Column pointers of `A`.
pub static SUB_A_COLPTR: [usize; 112] = [
    0, 3, 6, 11, 13, 16, 20, 23, 26, 31, 33, 39, 47, 50, 53, 58, 60, 66, 74, 77, 80, 85, 87, 93,
    101, 104, 107, 112, 114, 120, 128, 131, 134, 139, 141, 147, 155, 158, 161, 166, 168, 174, 182,
    184, 186, 187, 188, 191, 195, 199, 203, 207, 211, 215, 219, 223, 224, 225, 226, 227, 228, 229,
    230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245, 246, 247, 248,
    249, 250, 251, 252, 253, 254, 255, 256, 257, 258, 259, 260, 261, 262, 263, 264, 265, 266, 267,
    268, 269, 270, 271, 272, 273, 274, 275, 276, 277, 278, 279,
];
///Row indices of `A`.
pub static SUB_A_ROWVAL: [usize; 279] = [
    0, 3, 28, 1, 3, 29, 0, 1, 2, 3, 30, 3, 31, 0, 1, 3, 0, 1, 2, 3, 0, 4, 7, 1, 5, 7, 2, 4, 5, 6,
    7, 3, 7, 0, 1, 3, 4, 5, 7, 0, 1, 2, 3, 4, 5, 6, 7, 4, 8, 11, 5, 9, 11, 6, 8, 9, 10, 11, 7, 11,
    4, 5, 7, 8, 9, 11, 4, 5, 6, 7, 8, 9, 10, 11, 8, 12, 15, 9, 13, 15, 10, 12, 13, 14, 15, 11, 15,
    8, 9, 11, 12, 13, 15, 8, 9, 10, 11, 12, 13, 14, 15, 12, 16, 19, 13, 17, 19, 14, 16, 17, 18, 19,
    15, 19, 12, 13, 15, 16, 17, 19, 12, 13, 14, 15, 16, 17, 18, 19, 16, 20, 23, 17, 21, 23, 18, 20,
    21, 22, 23, 19, 23, 16, 17, 19, 20, 21, 23, 16, 17, 18, 19, 20, 21, 22, 23, 20, 24, 27, 21, 25,
    27, 22, 24, 25, 26, 27, 23, 27, 20, 21, 23, 24, 25, 27, 20, 21, 22, 23, 24, 25, 26, 27, 24, 32,
    25, 33, 26, 27, 24, 25, 27, 24, 25, 26, 27, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14,
    15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12,
    13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10,
    11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27,
];
///Stored position of each walk entry of `A`.
pub static SUB_A_SLOT: [usize; 279] = [
    20, 0, 6, 13, 33, 16, 39, 195, 223, 251, 23, 3, 7, 14, 34, 17, 40, 196, 224, 252, 26, 8, 18,
    41, 197, 225, 253, 31, 1, 4, 9, 11, 15, 35, 19, 42, 198, 226, 254, 47, 21, 27, 36, 60, 43, 66,
    199, 227, 255, 50, 24, 28, 37, 61, 44, 67, 200, 228, 256, 53, 29, 45, 68, 201, 229, 257, 58,
    22, 25, 30, 32, 38, 62, 46, 69, 202, 230, 258, 74, 48, 54, 63, 87, 70, 93, 203, 231, 259, 77,
    51, 55, 64, 88, 71, 94, 204, 232, 260, 80, 56, 72, 95, 205, 233, 261, 85, 49, 52, 57, 59, 65,
    89, 73, 96, 206, 234, 262, 101, 75, 81, 90, 114, 97, 120, 207, 235, 263, 104, 78, 82, 91, 115,
    98, 121, 208, 236, 264, 107, 83, 99, 122, 209, 237, 265, 112, 76, 79, 84, 86, 92, 116, 100,
    123, 210, 238, 266, 128, 102, 108, 117, 141, 124, 147, 211, 239, 267, 131, 105, 109, 118, 142,
    125, 148, 212, 240, 268, 134, 110, 126, 149, 213, 241, 269, 139, 103, 106, 111, 113, 119, 143,
    127, 150, 214, 242, 270, 155, 129, 135, 144, 168, 151, 174, 215, 243, 271, 158, 132, 136, 145,
    169, 152, 175, 216, 244, 272, 161, 137, 153, 176, 217, 245, 273, 166, 130, 133, 138, 140, 146,
    170, 154, 177, 218, 246, 274, 182, 156, 162, 171, 188, 178, 191, 219, 247, 275, 184, 159, 163,
    172, 189, 179, 192, 220, 248, 276, 186, 164, 180, 193, 221, 249, 277, 187, 157, 160, 165, 167,
    173, 190, 181, 194, 222, 250, 278, 2, 5, 10, 12, 183, 185,
];
///Column pointers of `G`.
pub static SUB_G_COLPTR: [usize; 112] = [
    0, 0, 0, 0, 1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31, 33, 35, 37, 39, 41, 43,
    45, 47, 49, 51, 53, 55, 57, 59, 61, 63, 65, 67, 69, 71, 73, 75, 77, 77, 77, 79, 80, 82, 84, 87,
    90, 93, 96, 99, 102, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119,
    120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136, 137, 138,
    139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149, 150, 151, 152, 153, 154, 155, 156, 157,
    158, 159, 160, 161,
];
///Row indices of `G`.
pub static SUB_G_ROWVAL: [usize; 161] = [
    85, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 85, 86, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 86, 87, 20,
    21, 22, 23, 24, 25, 26, 27, 28, 29, 87, 88, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 88, 89, 40,
    41, 42, 43, 44, 45, 46, 47, 48, 49, 89, 90, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 90, 91, 60,
    61, 62, 63, 64, 65, 91, 66, 67, 68, 69, 70, 71, 84, 72, 73, 84, 74, 75, 84, 76, 77, 84, 78, 79,
    84, 80, 81, 84, 82, 83, 84, 92, 93, 94, 95, 100, 101, 102, 103, 108, 109, 110, 111, 116, 117,
    118, 119, 124, 125, 126, 127, 132, 133, 134, 135, 140, 141, 142, 143, 96, 97, 98, 99, 104, 105,
    106, 107, 112, 113, 114, 115, 120, 121, 122, 123, 128, 129, 130, 131, 136, 137, 138, 139, 144,
    145, 146, 147,
];
///Stored position of each walk entry of `G`.
pub static SUB_G_SLOT: [usize; 161] = [
    1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 25, 26, 27, 28, 29, 30,
    31, 32, 33, 34, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58,
    61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 73, 74, 75, 76, 77, 78, 80, 81, 82, 83, 84, 85, 87, 88,
    90, 91, 93, 94, 96, 97, 99, 100, 102, 103, 86, 89, 92, 95, 98, 101, 104, 11, 0, 23, 12, 35, 24,
    47, 36, 59, 48, 71, 60, 79, 72, 105, 106, 107, 108, 133, 134, 135, 136, 109, 110, 111, 112,
    137, 138, 139, 140, 113, 114, 115, 116, 141, 142, 143, 144, 117, 118, 119, 120, 145, 146, 147,
    148, 121, 122, 123, 124, 149, 150, 151, 152, 125, 126, 127, 128, 153, 154, 155, 156, 129, 130,
    131, 132, 157, 158, 159, 160,
];
///Structural pattern of the transition matrix.
pub static PHI_PATTERN: [(usize, usize); 9] = [
    (0, 0),
    (0, 2),
    (1, 1),
    (1, 2),
    (2, 2),
    (3, 0),
    (3, 1),
    (3, 2),
    (3, 3),
];
///Structural pattern of the control matrices.
pub static GAMMA_PATTERN: [(usize, usize); 7] =
    [(0, 0), (0, 1), (1, 0), (1, 1), (2, 1), (3, 0), (3, 1)];
/// Conic sizes of the subproblem.
pub const CONIC_DIMS: ConicDims = ConicDims {
    n: 111,
    p: 34,
    m: 148,
    l: 148,
    num_soc: 0,
    nnz_p: 55,
    nnz_a: 279,
    nnz_g: 161,
    nnz_kkt: 453,
    nnz_l: 544,
    nb: 140,
};
/// Sizes of the subproblem walk.
pub const SUB_DIMS: SubproblemDims = SubproblemDims {
    n: 111,
    p: 34,
    m: 148,
    l: 148,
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
    p.obstacle.all_finite() && p.radius.all_finite()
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
