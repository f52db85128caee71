dbscan: {eps: 0.3, min_pts: 4}
voxel:
  size: 0.1
ground:
  enabled: true
  local: false
