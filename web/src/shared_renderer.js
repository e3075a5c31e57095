// One WebGL context for the whole page (browsers allow about 16): every view renders its scene
// with it and copies the picture into its own 2D canvas.
import { Color, WebGLRenderer } from "three";

export const BACKGROUND = new Color(0xf4f4f4);

export class SharedRenderer {
  constructor() {
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setClearColor(BACKGROUND);
  }

  draw(scene, camera, canvas) {
    this.renderer.setSize(canvas.width, canvas.height, false);
    this.renderer.render(scene, camera);
    const context = canvas.getContext("2d");
    context.clearRect(0, 0, canvas.width, canvas.height);
    context.drawImage(this.renderer.domElement, 0, 0);
  }
}
