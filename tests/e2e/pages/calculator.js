// Page object for the calculator: one panel at a time, fields found by the core's field ids.

/** The conventions bar is one summary line until it is opened: opens it, as a user clicks it. */
export async function conventionsBar(page) {
  const bar = page.locator('#conventions-bar');
  if (!(await bar.evaluate((d) => d.open))) await bar.locator('summary').click();
  return page;
}

export class Calculator {
  constructor(page) {
    this.page = page;
  }

  /** Opens a panel. Specs read decimals unless they ask for exact values (the page's default). */
  async open(panel = '', { exact = false } = {}) {
    await this.page.goto(panel ? `./#${panel}` : './');
    await this.page.locator('body[data-ready="true"]').waitFor();
    this.panel = this.page.locator('section.panel:not([hidden])');
    await this.panel.getByTestId('result-main').waitFor();
    // A student at work: a first key press fetches the second module (checker, copying,
    // practice; main.js), which the tests then find here.
    await this.page.keyboard.press('Shift');
    await this.page.locator('body[data-extra="ready"]').waitFor();
    const box = this.page.locator('#opt-exact');
    if ((await box.isChecked()) !== exact) {
      // As a user would: open the bar, tick, close it again.
      await conventionsBar(this.page);
      await box.setChecked(exact);
      await this.page.locator('#conventions-bar > summary').click();
    }
    await this.panel.getByTestId('result-main').waitFor();
  }

  field(id) {
    return this.panel.locator(`[data-field="${id}"]`);
  }

  /** Types like a user: clears the field, then presses the keys one by one. */
  async type(id, text) {
    const input = this.field(id);
    await input.fill('');
    if (text) await input.pressSequentially(text);
  }

  /** Types a vector or quaternion component by component: `id.x`, `id.y`, `id.z` (and `id.w`). */
  async typeVector(id, texts) {
    for (const [k, text] of texts.entries()) await this.type(`${id}.${'xyzw'[k]}`, text);
  }

  /** Replaces a field's text in one edit, as a paste does. */
  async paste(id, text) {
    await this.field(id).fill(text);
  }

  /** Types the i-th point's coordinates (points are numbered from 0). */
  async setPoint(i, x, y, z) {
    await this.type(`points.${i}.x`, x);
    await this.type(`points.${i}.y`, y);
    await this.type(`points.${i}.z`, z);
  }

  async select(id, value) {
    await this.field(id).selectOption(value);
  }

  get output() {
    return this.panel.getByTestId('output');
  }

  get matrix() {
    return this.panel.getByTestId('result-matrix');
  }

  /** The result matrix as shown: rows of strings. */
  async matrixShown() {
    const rows = this.matrix.locator('tr');
    const out = [];
    for (let i = 0; i < (await rows.count()); i++) out.push(await rows.nth(i).locator('td').allTextContents());
    return out;
  }

  /** The cells of the result with this key (for example point.1, quaternion). */
  result(key) {
    return this.panel.locator(`figure[data-key="${key}"] td`);
  }

  errorFor(field) {
    return this.panel.locator(`[data-error-for="${field}"]`);
  }

  stepTitles() {
    return this.panel.getByTestId('steps').locator('summary');
  }
}
