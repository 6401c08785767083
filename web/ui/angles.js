// Angles in the user interface are in the unit the user chose ('deg' or
// 'rad'), in quatkit always radians.  Uses the package's own conversions
// when it exports them (degreesFromRadians / radiansFromDegrees, mirroring
// the core's), else the plain unit change.

export const angleUnits = ['deg', 'rad'];

export const degrees = (qk, rad) => (qk.degreesFromRadians ? qk.degreesFromRadians(rad) : (rad * 180) / Math.PI);
export const radians = (qk, deg) => (qk.radiansFromDegrees ? qk.radiansFromDegrees(deg) : (deg * Math.PI) / 180);

/** An angle in radians, in `unit`. */
export const toUnit = (qk, rad, unit) => (unit === 'rad' ? rad : degrees(qk, rad));
/** An angle in `unit`, in radians. */
export const fromUnit = (qk, value, unit) => (unit === 'rad' ? value : radians(qk, value));
/** Decimals an angle field shows in `unit` (about the same resolution: 0.001° ≈ 2e−5 rad). */
export const angleDecimals = (unit) => (unit === 'rad' ? 6 : 3);
