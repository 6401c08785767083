// Keeps a canvas's backing store at its CSS size × devicePixelRatio and
// reports the size to draw at.
export function fitCanvas(canvas, onResize) {
  const size = { width: 300, height: 150, dpr: 1 };
  const measure = () => {
    const rect = canvas.getBoundingClientRect();
    const dpr = Math.min(2, window.devicePixelRatio || 1);
    const width = Math.max(1, Math.round(rect.width));
    const height = Math.max(1, Math.round(rect.height));
    if (width === size.width && height === size.height && dpr === size.dpr) return;
    Object.assign(size, { width, height, dpr });
    canvas.width = Math.round(width * dpr);
    canvas.height = Math.round(height * dpr);
    onResize();
  };
  new ResizeObserver(measure).observe(canvas);
  measure();
  return size;
}
