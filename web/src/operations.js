// The operations of the transformation half, as forms: each has fields (with the core's field ids)
// and defaults taken from the lecture's examples. `kind` decides how a field is drawn:
//   number | angle (unit shown next to it) | vec3 (three inputs, ids .x .y .z) | select | text
//   | matrix4 (sixteen inputs, ids rows.i.j)

const v3 = (x, y, z) => [String(x), String(y), String(z)];
const IDENTITY = [
  ['1', '0', '0', '0'],
  ['0', '1', '0', '0'],
  ['0', '0', '1', '0'],
  ['0', '0', '0', '1'],
];

export const OPERATIONS = {
  translate: {
    title: 'Translation T(d)',
    fields: [{ id: 'd', kind: 'vec3', label: 'd', names: ['dx', 'dy', 'dz'], value: v3(2, -1, 3) }],
  },
  scale: {
    title: 'Scale S(sx, sy, sz)',
    fields: [
      { id: 's', kind: 'vec3', label: 's', names: ['sx', 'sy', 'sz'], value: v3(2, 0.5, 1) },
      { id: 'about', kind: 'select', label: 'About', options: [['origin', 'the origin'], ['fixed', 'a fixed point pf']], value: 'origin' },
      { id: 'fixed', kind: 'vec3', label: 'Fixed point pf', names: ['xf', 'yf', 'zf'], value: v3(1, 1, 0), when: (v) => v.about === 'fixed' },
    ],
    request: (v) => ({ s: v.s, fixed: v.about === 'fixed' ? v.fixed : undefined }),
  },
  shear: {
    title: 'Shear H(θ)',
    fields: [
      {
        id: 'plane', kind: 'select', label: 'Plane',
        options: [['xy', 'Hxy: x′ = x + y·k'], ['xz', 'Hxz: x′ = x + z·k'], ['yx', 'Hyx: y′ = y + x·k'], ['yz', 'Hyz: y′ = y + z·k'], ['zx', 'Hzx: z′ = z + x·k'], ['zy', 'Hzy: z′ = z + y·k']],
        value: 'xy',
      },
      { id: 'by', kind: 'select', label: 'Given as', options: [['angle', 'the angle θ (k = cot θ)'], ['factor', 'the factor k']], value: 'angle' },
      { id: 'value', kind: 'number', label: 'θ or k', value: '60', angleWhen: (v) => v.by === 'angle' },
    ],
  },
  rotate: {
    title: 'Rotation Rx, Ry, Rz',
    fields: [
      { id: 'axis', kind: 'select', label: 'Axis', options: [['x', 'x'], ['y', 'y'], ['z', 'z']], value: 'z' },
      { id: 'angle', kind: 'angle', label: 'Angle θ', value: '30' },
    ],
  },
  euler: {
    title: 'Euler angles',
    fields: [
      {
        id: 'sequence', kind: 'text', label: 'Sequence (ZYX = intrinsic, xyz = extrinsic)', value: 'ZYX',
        hint: 'The lecture: R = Rz(θz)·Ry(θy)·Rx(θx) is ZYX with (θz, θy, θx).',
      },
      { id: 'angles', kind: 'angles3', label: 'θ₁, θ₂, θ₃ (in the order of the letters)', value: v3(30, 45, 60) },
    ],
  },
  pivot: {
    title: 'Rotation about a pivot',
    fields: [
      { id: 'pivot', kind: 'vec3', label: 'Pivot pf', names: ['xf', 'yf', 'zf'], value: v3(1, 1, 0) },
      { id: 'axis', kind: 'vec3', label: 'Axis direction', names: ['ax', 'ay', 'az'], value: v3(0, 0, 1) },
      { id: 'angle', kind: 'angle', label: 'Angle θ', value: '90' },
    ],
  },
  arbitrary_axis: {
    title: 'Axis through P1 and P2 (7 matrices)',
    fields: [
      { id: 'p1', kind: 'vec3', label: 'P1', names: ['x1', 'y1', 'z1'], value: v3(1, 2, 3) },
      { id: 'p2', kind: 'vec3', label: 'P2', names: ['x2', 'y2', 'z2'], value: v3(2, 4, 5) },
      { id: 'angle', kind: 'angle', label: 'Angle θ', value: '60' },
    ],
  },
  rodrigues: {
    title: 'Rodrigues (axis and angle)',
    fields: [
      { id: 'axis', kind: 'vec3', label: 'Axis a', names: ['ax', 'ay', 'az'], value: v3(1, 1, 1) },
      { id: 'angle', kind: 'angle', label: 'Angle θ', value: '120' },
    ],
  },
  matrix: {
    title: 'A 4×4 matrix',
    fields: [
      { id: 'rows', kind: 'matrix4', label: 'M (row by row)', value: IDENTITY },
      { id: 'paste', kind: 'textarea', label: 'or paste it (MATLAB, NumPy, sympy, PyTorch, LaTeX, Mathematica, Markdown, plain): it fills the grid', value: '', fills: 'rows' },
    ],
  },
};

const q4 = (x, y, z, w) => [String(x), String(y), String(z), String(w)];
const FROM = (...kinds) => (v) => kinds.includes(v.from);
const ALGEBRA = (...kinds) => (v) => kinds.includes(v.kind);
/** The algebra panel computes the lecture's qq′: chosen as such, or "product" with the bar set so. */
export const lectureProduct = (v, conventions) => v.kind === 'lecture_product' || (v.kind === 'product' && conventions.product === 'lecture');

/** The quaternion half: sent to computeRotation. */
export const ROTATION_OPERATIONS = {
  convert: {
    title: 'Convert a rotation',
    fields: [
      {
        id: 'from', kind: 'select', label: 'From',
        options: [['quaternion', 'a quaternion q'], ['axis_angle', 'an axis and angle'], ['rotation_vector', 'a rotation vector θ·a'], ['matrix', 'a 3×3 rotation matrix'], ['euler', 'Euler angles']],
        value: 'quaternion',
      },
      { id: 'q', kind: 'quat4', label: 'q', value: q4(0.1, 0.2, 0.3, 0.9), when: FROM('quaternion') },
      { id: 'q_paste', kind: 'textarea', label: 'or paste q (x, y, z, w in any format, e.g. scipy as_quat()): it fills q', value: '', when: FROM('quaternion'), fills: 'q' },
      { id: 'axis', kind: 'vec3', label: 'Axis a', names: ['ax', 'ay', 'az'], value: v3(1, 1, 0), when: FROM('axis_angle') },
      { id: 'angle', kind: 'angle', label: 'Angle θ', value: '90', when: FROM('axis_angle') },
      { id: 'rotvec', kind: 'vec3', label: 'Rotation vector (length = angle)', names: ['rx', 'ry', 'rz'], value: v3(0, 0, 90), when: FROM('rotation_vector'), angle: true },
      { id: 'rows', kind: 'matrix3', label: 'R (row by row)', value: [['0', '-1', '0'], ['1', '0', '0'], ['0', '0', '1']], when: FROM('matrix') },
      { id: 'paste', kind: 'textarea', label: 'or paste R (any format): it fills the grid', value: '', when: FROM('matrix'), fills: 'rows' },
      { id: 'sequence', kind: 'text', label: 'Sequence (ZYX = intrinsic, xyz = extrinsic)', value: 'ZYX', when: FROM('euler') },
      { id: 'angles', kind: 'angles3', label: 'θ₁, θ₂, θ₃', value: v3(30, 45, 60), when: FROM('euler') },
      { id: 'to_sequence', kind: 'text', label: 'Euler angles out, in sequence', value: 'ZYX', hint: 'The lecture: ZYX, R = Rz·Ry·Rx.' },
    ],
    request: (v) => ({
      from: v.from,
      q: v.from === 'quaternion' ? v.q : undefined,
      q_paste: v.from === 'quaternion' ? v.q_paste : undefined,
      axis: v.from === 'axis_angle' ? v.axis : undefined,
      angle: v.from === 'axis_angle' ? v.angle : undefined,
      rotvec: v.from === 'rotation_vector' ? v.rotvec : undefined,
      rows: v.from === 'matrix' ? v.rows : undefined,
      paste: v.from === 'matrix' ? v.paste : undefined,
      sequence: v.from === 'euler' ? v.sequence : undefined,
      angles: v.from === 'euler' ? v.angles : undefined,
      to_sequence: v.to_sequence,
    }),
  },
  algebra: {
    title: 'Quaternion algebra',
    fields: [
      {
        id: 'kind', kind: 'select', label: 'Operation',
        options: [
          ['product', 'product (as the bar: Hamilton p·q or the lecture qq′)'], ['lecture_product', "the lecture's product qq′ (= Hamilton's q′·q)"], ['dot', 'dot product p·q'],
          ['angle', 'angle between orientations'], ['add', 'sum p + q'], ['negate', 'negation −q'], ['magnitude', 'magnitude |q|'], ['normalise', 'unit form, identities, q ≡ −q'],
          ['conjugate', 'conjugate q*'], ['inverse', 'inverse q⁻¹'], ['exp', 'exponential exp q'], ['log', 'logarithm log q'],
          ['power', 'power q^t'], ['rotate', 'rotate a vector by q'],
        ],
        value: 'product',
      },
      // Two operands are laid out in the order of the formula: the first factor (id p) above the
      // second (id q). In the lecture's qq′ the first is its q and the second its q′.
      { id: 'p', kind: 'quat4', label: (v, c) => (lectureProduct(v, c) ? 'q (first factor of qq′)' : v.kind === 'product' ? 'p (left factor of p·q)' : 'p'), value: q4(0.5, 0.5, 0.5, 0.5), when: ALGEBRA('product', 'lecture_product', 'dot', 'angle', 'add') },
      { id: 'q', kind: 'quat4', label: (v, c) => (lectureProduct(v, c) ? 'q′ (second factor of qq′)' : v.kind === 'product' ? 'q (right factor of p·q)' : 'q'), value: q4(0, 0, 0.382683, 0.92388) },
      { id: 't', kind: 'number', label: 'Exponent t', value: '0.5', when: ALGEBRA('power') },
      { id: 'v', kind: 'vec3', label: 'Vector v', names: ['vx', 'vy', 'vz'], value: v3(1, 0, 0), when: ALGEBRA('rotate') },
    ],
    request: (v) => ({
      kind: v.kind,
      q: v.q,
      p: ['product', 'lecture_product', 'dot', 'angle', 'add'].includes(v.kind) ? v.p : undefined,
      t: v.kind === 'power' ? v.t : undefined,
      v: v.kind === 'rotate' ? v.v : undefined,
    }),
  },
};

/** Keyframe forms of the interpolation panel (ids under keys.i). */
export const KEY_OPERATIONS = {
  key_quaternion: { title: 'Quaternion keyframe', fields: [{ id: 'q', kind: 'quat4', label: 'q', value: q4(0, 0, 0, 1) }] },
  key_axis_angle: {
    title: 'Axis–angle keyframe',
    fields: [
      { id: 'axis', kind: 'vec3', label: 'Axis', names: ['ax', 'ay', 'az'], value: v3(0, 0, 1) },
      { id: 'angle', kind: 'angle', label: 'Angle', value: '90' },
    ],
  },
  key_euler: { title: 'Euler keyframe', fields: [{ id: 'angles', kind: 'angles3', label: 'θ₁, θ₂, θ₃', value: v3(0, 0, 0) }] },
};

/** Operations that can stand inside a chain, or be inverted or decomposed. */
export const ITEM_OPS = ['translate', 'scale', 'shear', 'rotate', 'euler', 'pivot', 'arbitrary_axis', 'rodrigues', 'matrix'];

/** The panels of the page, in order. Composite panels edit other operations. */
export const PANELS = [
  { id: 'translate', op: 'translate', group: 'basic', short: 'Translate' },
  { id: 'scale', op: 'scale', group: 'basic', short: 'Scale' },
  { id: 'shear', op: 'shear', group: 'basic', short: 'Shear' },
  { id: 'rotate', op: 'rotate', group: 'rotations', short: 'Rx, Ry, Rz' },
  { id: 'euler', op: 'euler', group: 'rotations', short: 'Euler angles' },
  { id: 'pivot', op: 'pivot', group: 'rotations', short: 'About a pivot' },
  { id: 'arbitrary_axis', op: 'arbitrary_axis', group: 'rotations', short: 'Axis P1P2 (7 matrices)' },
  { id: 'rodrigues', op: 'rodrigues', group: 'rotations', short: 'Rodrigues' },
  { id: 'chain', composite: 'chain', title: 'Chain of transformations', group: 'composing', short: 'Chain' },
  { id: 'inverse', composite: 'inverse', title: 'Inverse and determinant', group: 'composing', short: 'Inverse' },
  { id: 'decompose', composite: 'decompose', title: 'Decompose T·R·H·S', group: 'composing', short: 'Decompose' },
  { id: 'convert', rotation: 'convert', group: 'quaternions', short: 'Convert' },
  { id: 'algebra', rotation: 'algebra', group: 'quaternions', short: 'Algebra' },
  { id: 'interpolate', interpolation: true, title: 'Interpolation: LERP, SLERP, SQUAD', group: 'interpolation', short: 'LERP · SLERP · SQUAD' },
];

/** The menu's groups, as the lecture groups its topics. */
export const GROUPS = [
  ['basic', 'Basic'],
  ['rotations', 'Rotations'],
  ['composing', 'Composing'],
  ['quaternions', 'Quaternions'],
  ['interpolation', 'Interpolation'],
];
