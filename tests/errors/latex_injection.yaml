# A parameter's latex symbol is copied into LaTeX and Markdown: only a safe subset is accepted.
bgc: 1
model: latex_injection
parameters:
  m:  {value: 1, latex: "\\input{/etc/passwd}"}
  k:  {value: 1, latex: 'k_{\write18{touch pwned}}'}
  c:  {value: 1, latex: "^^5cinput{x}"}
  d:  {value: 1, latex: "d$ \\immediate $"}
  es: {value: 1, latex: "e_{s"}
  ok: {value: 1, latex: "\\hat{\\omega}_{\\mathrm{w}}'"}
elements:
  src:    {type: Se, effort: c*d*es*ok}
  mass:   {type: I, mass: m}
  spring: {type: C, stiffness: k}
  j:      {type: "1"}
bonds:
  - src -> j
  - j -> mass
  - j -> spring
# expect: 5:26: BGC103
# expect: 6:29: BGC103
# expect: 7:26: BGC103
# expect: 8:27: BGC103
# expect: 9:28: BGC103
