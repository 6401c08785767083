// Degrees in the user interface, radians in quatkit.  Uses the package's
// own conversions when it exports them (degreesFromRadians /
// radiansFromDegrees, mirroring the core's), else the plain unit change.

export const degrees = (qk, rad) => (qk.degreesFromRadians ? qk.degreesFromRadians(rad) : (rad * 180) / Math.PI);
export const radians = (qk, deg) => (qk.radiansFromDegrees ? qk.radiansFromDegrees(deg) : (deg * Math.PI) / 180);
