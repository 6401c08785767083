// WCAG 2 relative luminance and contrast ratio of computed colours, for the browser suites.
/** From "rgb(r, g, b)" strings. */
const channels = (css) => css.match(/[\d.]+/g).slice(0, 3).map(Number);
export const luminance = (css) => {
  const [r, g, b] = channels(css).map((v) => {
    const c = v / 255;
    return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  });
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
};
export const contrast = (a, b) => {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
};
