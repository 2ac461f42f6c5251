config_version: 1
plugin_dirs: [a, b
seed: 2
