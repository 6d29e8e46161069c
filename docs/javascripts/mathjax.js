// MathJax configuration for pymdownx.arithmatex (generic mode): \( \) inline, \[ \] display.
// Each page is a full page load (the theme's instant navigation is off), so MathJax typesets
// the page once when it has loaded; no re-typesetting hook is needed.
window.MathJax = {
  tex: {
    inlineMath: [["\\(", "\\)"]],
    displayMath: [["\\[", "\\]"]],
    processEscapes: true,
    processEnvironments: true,
  },
  options: {
    ignoreHtmlClass: ".*|",
    processHtmlClass: "arithmatex",
  },
};
