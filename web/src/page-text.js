// The page's own texts in the language in use: index.html's marked texts, the glossary, and the
// language switch in the header.
import { el } from './dom.js';
import { t, setLanguage, onLanguage, language, LANGUAGES, glossary, loadCatalogue } from './i18n.js';
import { notice } from './notice.js';

/** The page's own texts in index.html (marked data-i18n; aria-labels marked data-i18n-label),
 * from their English. */
export function translateStatic() {
  for (const node of document.querySelectorAll('[data-i18n]')) {
    if (node.dataset.en === undefined) node.dataset.en = node.textContent.replace(/\s+/g, ' ').trim();
    node.textContent = t(node.dataset.en);
  }
  for (const node of document.querySelectorAll('[data-i18n-label]')) {
    if (node.dataset.enLabel === undefined) node.dataset.enLabel = node.getAttribute('aria-label');
    node.setAttribute('aria-label', t(node.dataset.enLabel));
  }
  for (const node of document.querySelectorAll('[data-i18n-empty]')) {
    if (node.dataset.enEmpty === undefined) node.dataset.enEmpty = node.dataset.empty;
    node.dataset.empty = t(node.dataset.enEmpty);
  }
  if (document.documentElement.dataset.enTitle === undefined) document.documentElement.dataset.enTitle = document.title;
  document.title = t(document.documentElement.dataset.enTitle);
}

/** The glossary (English ↔ Korean), filled when it is first opened (Korean's catalogue is
 * fetched then, in English too). */
export function glossaryBox() {
  const box = document.getElementById('glossary');
  const fill = async () => {
    await loadCatalogue();
    const head = el('tr');
    head.append(el('th', { scope: 'col' }, 'English'), el('th', { scope: 'col' }, '한국어'));
    const rows = glossary().map(([ko, en]) => {
      const tr = el('tr');
      tr.append(el('td', { lang: 'en' }, en), el('td', { lang: 'ko' }, ko));
      return tr;
    });
    const table = el('table', { 'data-testid': 'glossary-table' });
    const thead = el('thead');
    thead.append(head);
    const tbody = el('tbody');
    tbody.append(...rows);
    table.append(thead, tbody);
    document.getElementById('glossary-body').replaceChildren(table);
  };
  box.addEventListener('toggle', () => { if (box.open) fill().catch(() => {}); });
  document.getElementById('glossary-open').addEventListener('click', () => {
    box.open = true;
    box.scrollIntoView({ block: 'start' });
  });
}

/** The language switch in the header: every text changes in place (`redraw` draws what is not
 * index.html's), the inputs stay. */
export function languageSwitch(redraw) {
  const select = document.getElementById('lang');
  select.replaceChildren(...LANGUAGES.map(([id, name]) => el('option', { value: id, lang: id }, name)));
  select.value = language();
  select.addEventListener('change', () => {
    setLanguage(select.value).catch((err) => notice(String(err)));
  });
  onLanguage(() => {
    select.value = language();
    translateStatic();
    redraw();
  });
}
