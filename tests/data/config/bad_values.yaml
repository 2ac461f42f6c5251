config_version: 2
runtime:
  mode: fast
  strict: yes
  reorder_window_s: "0.1"
  realtime_rate: 0
output:
  run_dir: [a]
  save_label_images_every: -1
classes:
  - {id: 1, name: lane_line}
  - {id: 1, name: arrow, spq_weight: x}
  - name: zebra
