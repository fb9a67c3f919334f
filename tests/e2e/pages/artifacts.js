// Where the specs write what a person looks at afterwards (screenshots): tests/artifacts/,
// found from this file, so that the place does not depend on the directory the suite runs from.
import { fileURLToPath } from 'node:url';

/** The path of `name` (`screenshots/light-euler.png`) under tests/artifacts/. */
export function artifact(name) {
  return fileURLToPath(new URL(`../../artifacts/${name}`, import.meta.url));
}
