// Page object for the "rotate a point about a coordinate axis" panel.
export class RotateAxisPanel {
  constructor(page) {
    this.page = page;
    this.root = page.locator('#panel-rotate-axis');
    this.angle = page.locator('#angle');
    this.point = [page.locator('#px'), page.locator('#py'), page.locator('#pz')];
    this.output = page.locator('#rotate-axis-output');
    this.matrix = page.getByTestId('matrix');
    this.pointOut = page.getByTestId('point-out');
  }

  async open() {
    await this.page.goto('./');
    await this.page.locator('body[data-ready="true"]').waitFor();
  }

  async chooseAxis(axis) {
    await this.root.locator(`input[name="axis"][value="${axis}"]`).check();
  }

  /** Types like a user: clears the field, then presses the keys one by one. */
  async type(locator, text) {
    await locator.fill('');
    if (text) await locator.pressSequentially(text);
  }

  async setAngle(text) {
    await this.type(this.angle, text);
  }

  async setPoint(x, y, z) {
    for (const [i, v] of [x, y, z].entries()) await this.type(this.point[i], v);
  }

  /** The matrix as shown: 4 rows of 4 strings. */
  async matrixShown() {
    const rows = this.matrix.locator('tr');
    const out = [];
    for (let i = 0; i < (await rows.count()); i++) out.push(await rows.nth(i).locator('td').allTextContents());
    return out;
  }

  async pointShown() {
    return this.pointOut.locator('td').allTextContents();
  }

  errorFor(field) {
    return this.root.locator(`[data-error-for="${field}"]`);
  }
}
