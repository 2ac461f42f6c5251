rig_version: 1
cameras:
  - name: front
   model: pinhole
