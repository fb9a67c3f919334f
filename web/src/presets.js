// The lecture's worked examples, one click away on every panel. Each preset is a panel state
// (the same shape as a permalink's), validated like one before it is applied.
const E = (values) => ({ editor: values });
const P = (values, points) => ({ editor: values, points });

export const PRESETS = {
  translate: [
    ['T(d) with d = (2, −1, 3) (slide “3D Translation”)', P({ d: ['2', '-1', '3'] }, [['1', '2', '3']])],
    ['Undo it: T⁻¹ = T(−d)', P({ d: ['-2', '1', '-3'] }, [['3', '1', '6']])],
  ],
  scale: [
    ['S(2, 0.5, 1) about the origin (slide “3D Scale”)', P({ s: ['2', '0.5', '1'], about: 'origin' }, [['1', '2', '3']])],
    ['S(2, 2, 2) about the fixed point (1, 1, 0)', P({ s: ['2', '2', '2'], about: 'fixed', fixed: ['1', '1', '0'] }, [['1', '1', '0'], ['2', '1', '0']])],
  ],
  shear: [
    ['H_xy(θ) with θ = 60°: x′ = x + y·cot θ (slide “3D Shear”)', P({ plane: 'xy', by: 'angle', value: '60' }, [['0', '1', '0']])],
    ['θ = 45°: cot θ = 1, x′ = x + y', P({ plane: 'xy', by: 'angle', value: '45' }, [['0', '1', '0']])],
    ['θ = 90°: no shear (the identity)', P({ plane: 'xy', by: 'angle', value: '90' }, [['0', '1', '0']])],
  ],
  rotate: [
    ['Rz(30°) (slide “3D rotation in Z-axis”)', P({ axis: 'z', angle: '30' }, [['1', '0', '0']])],
    ['Rx(90°): y′ = y cos θ − z sin θ', P({ axis: 'x', angle: '90' }, [['0', '1', '0']])],
    ['Ry(θ) with θ = −45°', P({ axis: 'y', angle: '-45' }, [['1', '0', '0']])],
  ],
  euler: [
    ['R = Rz(θz)·Ry(θy)·Rx(θx) with (30°, 45°, 60°) (slide “Euler angles”)', P({ sequence: 'ZYX', angles: ['30', '45', '60'] }, [['1', '0', '0']])],
    ['The same rotation as extrinsic xyz (angles reversed)', P({ sequence: 'xyz', angles: ['60', '45', '30'] }, [['1', '0', '0']])],
    ['Proper Euler ZXZ', P({ sequence: 'ZXZ', angles: ['30', '45', '60'] }, [['1', '0', '0']])],
  ],
  pivot: [
    ['M = T(pf)·Rz(θ)·T(−pf), pf = (1, 1), θ = 90° (slide “Rotation about a pivot”)', P({ pivot: ['1', '1', '0'], axis: ['0', '0', '1'], angle: '90' }, [['2', '1', '0']])],
    ['Any axis: (1, 1, 1) through (1, 0, 0), 120°', P({ pivot: ['1', '0', '0'], axis: ['1', '1', '1'], angle: '120' }, [['1', '1', '0']])],
  ],
  arbitrary_axis: [
    ['P1 = (1, 2, 3), P2 = (2, 4, 5), θ = 60° (the 7-matrix method)', P({ p1: ['1', '2', '3'], p2: ['2', '4', '5'], angle: '60' }, [['1', '2', '3']])],
    ['An axis parallel to x: d = 0, Rx is the identity', P({ p1: ['0', '1', '1'], p2: ['5', '1', '1'], angle: '90' }, [['0', '2', '1']])],
  ],
  rodrigues: [
    ['Rotate about the x axis (slide: Rotate([1, 0, 0], θ))', E({ axis: ['1', '0', '0'], angle: '30', point: ['0', '1', '0'] })],
    ['Rotate about the y axis', E({ axis: ['0', '1', '0'], angle: '30', point: ['1', '0', '0'] })],
    ['Rotate about the z axis', E({ axis: ['0', '0', '1'], angle: '30', point: ['1', '0', '0'] })],
    ['120° about (1, 1, 1): the axes are permuted', E({ axis: ['1', '1', '1'], angle: '120', point: ['1', '2', '3'] })],
  ],
  chain: [
    ['Translate, then rotate, then scale', E({ items: [{ op: 'translate', values: { d: ['2', '-1', '3'] } }, { op: 'rotate', values: { axis: 'z', angle: '30' } }, { op: 'scale', values: { s: ['2', '0.5', '1'] } }] })],
    ['The pivot slide as a chain: T(−pf), Rz(90°), T(pf)', E({ items: [{ op: 'translate', values: { d: ['-1', '-1', '0'] } }, { op: 'rotate', values: { axis: 'z', angle: '90' } }, { op: 'translate', values: { d: ['1', '1', '0'] } }] })],
  ],
  inverse: [
    ['A rigid motion: Rᵀ and −Rᵀt', E({ op: 'pivot', values: { pivot: ['1', '1', '0'], axis: ['0', '0', '1'], angle: '90' } })],
    ['A scale about a point: the general inverse', E({ op: 'scale', values: { s: ['2', '4', '-8'], about: 'fixed', fixed: ['1', '1', '1'] } })],
  ],
  decompose: [
    ['An affine matrix with shear', E({ op: 'matrix', values: { rows: [['2', '-1', '0', '4'], ['1', '2', '0.5', '-1'], ['0', '0', '3', '2'], ['0', '0', '0', '1']] } })],
  ],
  convert: [
    ['q = [a·sin(θ/2), cos(θ/2)] from an axis and angle (slide “Quaternion as rotations”)', E({ from: 'axis_angle', axis: ['0', '0', '1'], angle: '90', to_sequence: 'ZYX' })],
    ['A non-unit quaternion: both matrix forms', E({ from: 'quaternion', q: ['0', '0', '2', '2'], to_sequence: 'ZYX' })],
    ['Euler → quaternion → Euler at gimbal lock', E({ from: 'euler', sequence: 'ZYX', angles: ['40', '90', '25'], to_sequence: 'ZYX' })],
    ['Matrix → quaternion (Rz(90°))', E({ from: 'matrix', rows: [['0', '-1', '0'], ['1', '0', '0'], ['0', '0', '1']], to_sequence: 'ZYX' })],
  ],
  algebra: [
    ["The inverse q⁻¹ = q*/|q|² (the slide's q*/|q| is a slip)", E({ kind: 'inverse', q: ['1', '2', '0', '2'] })],
    ["The lecture's product qq′ = Hamilton's q′·q", E({ kind: 'lecture_product', p: ['0', '0', '0.382683', '0.92388'], q: ['0.5', '0.5', '0.5', '0.5'] })],
    ['exp(vθ) = v sin θ + cos θ', E({ kind: 'exp', q: ['0', '0', '0.5', '0'] })],
    ['The angle between two orientations (half-angle remark)', E({ kind: 'angle', q: ['0', '0', '0.382683', '0.92388'], p: ['0', '0', '0', '1'] })],
  ],
  interpolate: [
    ['Euler keyframes through the lecture pipeline', { editor: { keys: [{ kind: 'euler', values: { angles: ['0', '0', '0'] } }, { kind: 'euler', values: { angles: ['90', '0', '0'] } }, { kind: 'euler', values: { angles: ['90', '60', '0'] } }, { kind: 'euler', values: { angles: ['0', '30', '45'] } }], t: '0.4', sequence: 'ZYX', shortest: true } }],
    ['Two keyframes: SLERP = SQUAD', { editor: { keys: [{ kind: 'axis_angle', values: { axis: ['0', '0', '1'], angle: '0' } }, { kind: 'axis_angle', values: { axis: ['0', '0', '1'], angle: '120' } }], t: '0.5', sequence: 'ZYX', shortest: true } }],
    ['The long way round (shortest path off)', { editor: { keys: [{ kind: 'quaternion', values: { q: ['0', '0', '0', '1'] } }, { kind: 'quaternion', values: { q: ['0', '0', '-0.707107', '-0.707107'] } }], t: '0.5', sequence: 'ZYX', shortest: false } }],
    ['A full turn the long way: z 0° → z 360° (q₂ = −q₁)', { editor: { keys: [{ kind: 'axis_angle', values: { axis: ['0', '0', '1'], angle: '0' } }, { kind: 'axis_angle', values: { axis: ['0', '0', '1'], angle: '360' } }], t: '0.25', sequence: 'ZYX', shortest: false } }],
  ],
};
