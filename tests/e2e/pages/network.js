// The network as a spec holds it: requests held back until the spec lets them go.

/** Holds back the page's requests for `pattern` until the returned function is called. */
export async function holdBack(page, pattern) {
  let release;
  const held = new Promise((resolve) => { release = resolve; });
  await page.route(pattern, async (route) => {
    await held;
    await route.continue();
  });
  return release;
}
