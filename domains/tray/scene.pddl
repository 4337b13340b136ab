; The tray scene: two cups and two plates on the shelf with the tray, the robot at the
; table, tap and kettle off. Goals come from catalog.yaml.
(define (problem tray-scene)
  (:domain tray)
  (:objects shelf - place
            cup1 cup2 - cup
            plate1 plate2 - plate)
  (:init (robot-at table) (tray-at shelf)
         (at cup1 shelf) (at cup2 shelf) (at plate1 shelf) (at plate2 shelf))
  (:goal (and (served cup1))))
