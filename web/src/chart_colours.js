// Colours of charts. In a model's view the type shows in the hue family: disks warm (red to
// yellow, magenta), annuli cool (green to blue). In a match view each matched pair gets its own
// distinct hue on both sides, and unmatched charts are grey; in a partial match one colour marks
// the whole matched region.
import { Color } from "three";

export const UNMATCHED = new Color(0.72, 0.72, 0.72);

// A partial match's one colour: the region of the model where the part sits, and the part's
// matched charts.
export const MATCHED_REGION = new Color().setHSL(0.07, 0.95, 0.5);

const GOLDEN = 0.618033988749895;

// The n-th chart of a type: hues spread by the golden ratio inside the type's family.
export function typeColour(type, n) {
  const t = (n * GOLDEN) % 1;
  const hue = type === "disk" ? (t * 0.2 + 0.93) % 1 : 0.33 + t * 0.33;
  const lightness = 0.45 + 0.15 * ((n * 0.37) % 1);
  return new Color().setHSL(hue, 0.75, lightness);
}

// Chart id -> colour for a model's own view, numbering each type on its own.
export function coloursByType(chartTypes) {
  const counts = { disk: 0, annulus: 0 };
  return chartTypes.map((type) => typeColour(type, counts[type]++));
}

// The colour of the k-th matched pair.
export function pairColour(k) {
  return new Color().setHSL((k * GOLDEN) % 1, 0.8, 0.5);
}

export function cssColour(colour) {
  return `#${colour.getHexString()}`;
}
