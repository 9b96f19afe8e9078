# expect: YAML syntax error: the parser cannot go on here: unexpected ','
# fuzz_config (2026-12-22): yaml-cpp 0.7 reports empty documents at a stray leading comma for
# ever; the lint stops and names it instead of hanging.
,perspecta: 1
