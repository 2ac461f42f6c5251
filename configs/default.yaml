# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# The demo run: the simulated garage (DESIGN.md §4). Built into avm-slam as
# <built-in>/configs/default.yaml, so `avm-slam run` works from any folder. Every key is
# documented in docs/configuration.md; keys left out take their defaults (see
# `avm-slam run --print-config`). Relative paths resolve against this file's folder, except
# output.run_dir (the working folder).
#
# A plugin slot is {plugin: <name>, params: {...}}; plugin "" switches the stage off. Slots of
# stages not built yet are empty here; the issue that builds a stage fills its slot.
config_version: 1          # schema version of this file; this build reads 1
seed: 1                    # all randomness is keyed by (seed, stream, frame, index)
plugin_dirs: []            # plugin folders searched after --plugin-dir, before AVM_PLUGIN_PATH

rig:
  file: ""                 # the vehicle's cameras, IMU, wheels and BEV geometry; "" = the
                           # source's (a dataset's rig.yaml; the simulator's, with its
                           # calibration errors)
  overrides: {}            # single rig keys for this run, e.g. cameras.front.params.fx: 401.0

source:                    # where sensor data comes from: garage_sim | dataset
  plugin: garage_sim       # the garage simulator (docs/simulator.md)
  params:
    rig: rigs/sim_garage.yaml   # the TRUE rig that renders; the pipeline gets it with errors
    seed: 1                # the garage, the drive and every noise
    streams: [bev, imu, wheels, ground_truth, truth_images]   # the AVM's BEV, not fisheyes
    target_length_m: 300   # [m] the demo drive, with a revisit after a long detour

init:
  timeout_s: 5.0           # [s] data time after the first image for every required sensor

runtime:
  mode: offline            # offline (as fast as possible, data time) | realtime (paced)
  strict: false            # true: a dropped or out-of-order message fails the run
  reorder_window_s: 0.1    # [s] how long messages wait to be put in time order
  realtime_rate: 1.0       # realtime mode: playback speed (2.0 = twice real time)

fusion:                    # odometry from IMU, wheels or both (the fusion-mode plugin)
  plugin: imu_wheel        # wheel | imu | imu_wheel (EKF: gyro drives, wheels measure)
  params: {}

frontend:                  # the perception chain (docs/frontend.md)
  stitcher:                # fisheye images -> BEV (paper Eq. 1); runs when the source streams
    plugin: lut_stitcher   # cameras (add `cameras` to source.params.streams); a source's BEV
    params: {}             # frames (an AVM unit's output, as here) skip it
  flare_remover:           # removes ceiling-light reflections from the BEV; "" = off
    plugin: specular
    params: {}
  segmenter:               # BEV -> class labels; "" = no perception
    plugin: classical
    params:
      scale: 0.25          # segment at 1/4 resolution: 4.2 cm/px on the demo's 1.05 cm/px BEV
  matcher:                 # frame-to-local-map registration of semantic points
    plugin: icp_line       # icp_line (point-to-line) | icp_point; "" = the prediction alone
    params: {}
  perception_cache: ""     # a run's perception.avmpc to replay instead of perceiving images
  keyframe:                # a keyframe when the frame shows enough new markings, or a fallback
    min_difference: 0.5    # fraction of the frame's 10 cm class cells the last keyframe lacks
    cell_size_m: 0.1       # [m] class-aware occupancy cell
    min_points: 50         # fewer semantic points: compare the BEV footprints instead
    max_translation_m: 5.0 # [m] fallback: travel since the last keyframe
    max_rotation_deg: 30.0 # [deg] fallback: turning since the last keyframe
    max_interval_s: 5.0    # [s] fallback: data time since the last keyframe; 0 = off
  tracking:                # in odom: the fusion prediction refined by the matcher
    local_map_keyframes: 10  # recent keyframes the matcher registers each frame against
    min_match_points: 30     # fewer points (after the voxel filter): the prediction stands
    voxel_m: 0.1             # [m] per-class voxel filter of frame and local map; 0 = off
    match_gate: 300          # d² of a match from the prediction beyond which it is down-weighted; 0 = off
    match_covariance_scale: 30  # factor on the matcher's covariance (frame-to-map calibration)
  extraction:              # semantic points from the labelled BEV (paper Eq. 3, 4)
    pixel_stride: 2        # [px] every n-th BEV pixel in u and v
    max_points: 20000      # per frame; thinned evenly beyond it
    skip_flare_pixels: true  # pixels the flare remover marks as flare give no point

backend:                   # the Mapping module (docs/mapping.md)
  enabled: true            # submaps and the global map from the tracked keyframes
  kinematic_constraints: true  # keyframe-keyframe edges from the fusion mode's
                               # pre-integration (the paper's "Add.")
  loop_detector:           # loop closure between submaps: spq | ordinary | "" (none)
    plugin: spq            # SPQ (docs/loops.md); its class weights: classes[].spq_weight
    params: {}
  loop_query_keyframes: 20 # keyframes whose points form a keyframe's loop query; 1 = itself
  submap:
    keyframes_per_submap: 10   # keyframes inserted into one submap
    next_submap_at: 0.5        # the next submap starts at this fraction (paper: 50 %)
    voxel_m: 0.05              # [m] per-class voxel filter of a frozen submap's points
  pose_graph:
    mode: se2              # se2 (x, y, yaw; DESIGN §5); the back-end builds se2 only
    max_iterations: 50     # solver iterations per global optimization
    loop_loss: cauchy      # robust loss of loop edges: cauchy | huber | none
    loop_loss_scale: 10.0  # in whitened residual units (1 = one standard deviation)

output:
  run_dir: runs/latest     # relative to the working folder
  save_label_images_every: 50   # every n-th perception frame's labels (+ flare mask, truth)
                                # into the run directory; 0 = none
  save_mapping_input: false     # mapping_input.avmkf, for `avm-slam map --from` to replay
  save_perception: false   # perception.avmpc, for frontend.perception_cache to replay
  dds:                     # docs/dds.md
    enabled: true          # publish pose, odometry, tf, status and map over Cyclone DDS
                           # (the code's default, for configs without this key: false)
    domain_id: -1          # -1 = $ROS_DOMAIN_ID when set, else 0
    topic_prefix: avm_slam # rt/avm_slam/pose, .../odom, .../status, .../map; tf on rt/tf
    peers: [127.0.0.1]     # unicast discovery; [] = Cyclone's config ($CYCLONEDDS_URI, multicast)
    publish_odom_tf: false # odom -> base_link on rt/tf too (map -> odom always)
    deadline_s: 0.3        # deadline QoS of pose and odometry: about three frame periods
    queue_capacity: 64     # frames waiting for the publishing thread; the oldest is dropped
    wait_for_subscribers: 0   # before the run, wait for this many pose subscribers ...
    wait_timeout_s: 10.0      # ... at most this long, then start with a warning
    linger_s: 0.0          # after the run, stay this long for late subscribers

classes:                   # semantic classes (DESIGN §5); id 255 is reserved for "ignore"
  - {id: 0, name: background, spq_weight: 0.0}
  - {id: 1, name: lane_line, spq_weight: 0.1}
  - {id: 2, name: parking_slot_line, spq_weight: 0.1}
  - {id: 3, name: zebra_crossing, spq_weight: 1.0}
  - {id: 4, name: arrow, spq_weight: 1.0}
  - {id: 5, name: other_paint, spq_weight: 0.5}
