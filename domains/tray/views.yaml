# Views of the tray domain: elementary attributes, then spatial relations, then
# devices. The derived predicate "served" is in no group: it joins the first view
# that holds everything its rule reads (clean, filled, at: view 2).
groups:
  elementary: [clean, filled, hot]
  spatial:    [at, on-tray, tray-at, robot-at, carrying]
  device:     [tap-on, kettle-on]
views:
  - [elementary]
  - [elementary, spatial]
  - [elementary, spatial, device]
