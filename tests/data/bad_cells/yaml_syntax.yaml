# A YAML syntax error: a value written after a value.
name: yaml_syntax
robots:
  - {name: ur10_1, base_xyz: [-0.56, 0.0, 0.0], home_q: [2.4593, -2.2921, 1.7499, -1.0286, -1.5708, -2.253]}
# expect: YAML syntax error: mapping values are not allowed here
tick_hz: 30: 60
bins: []
