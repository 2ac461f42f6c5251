rig_version: 1
cameras:
  - name: front
    model: kanala_brandt
    width: 1280
    height: 960
    T_base_cam: {}
  - name: left
    model: pinhole
    params: {fx: abc, fxx: 1, width: 1280, max_incidence_deg: 95}
    width: 640
    height: 480
    T_base_cam: {}
  - name: left cam
    model: ""
    width: 0
    T_base_cam: {}
