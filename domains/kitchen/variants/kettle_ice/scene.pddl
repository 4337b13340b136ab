; VARIANT kettle_ice: the kitchen scene of domains/kitchen/scene.pddl plus an
; electric kettle (empty, off, open, impermeable) and an ice bucket with ice
; cubes (cold), both on the table and distant from the hair dryer.
; The goal catalog (catalog.yaml) replaces the :goal below by each entry's goal.
;
; Scene: the robot hand is empty; the table holds the hair dryer, the plate, the
; tray, the glass, the mug, the white bread, the tea bags, the water pitcher, the
; milk pitcher, the cola bottle and the pringles box (pringles inside).  The
; water is cold (fresh from the tap); milk, cola and everything else are at room
; temperature (warm).  The fridge is empty.
; The other devices stand in the kitchen (inside nothing); all are off, the ones
; with a door or lid are closed.  Places without a door are open.
(define (problem kitchen-kettle-ice-scene)
  (:domain kitchen)
  (:objects
    robot_hand - a_hand
    table - a_table
    water milk cola white_bread pringles ice_cubes - a_food
    chamomile_tea_bag mint_tea_bag - a_tea_bag
    water_pitcher milk_pitcher cola_bottle plate pringles_box glass mug tray
      ice_bucket - a_container
    toaster - a_toaster
    kettle - a_kettle
    microwave - a_microwave
    blender - a_blender
    hair_dryer - a_hair_dryer
    fridge - a_fridge
    contact_grill - a_contact_grill)
  (:init
    ; ---- R: everything is present
    (present robot_hand) (present table)
    (present water) (present milk) (present cola) (present white_bread)
    (present pringles) (present chamomile_tea_bag) (present mint_tea_bag)
    (present water_pitcher) (present milk_pitcher) (present cola_bottle)
    (present plate) (present pringles_box) (present glass) (present mug)
    (present tray) (present toaster) (present microwave) (present blender)
    (present hair_dryer) (present fridge) (present contact_grill)
    (present ice_cubes) (present ice_bucket) (present kettle)

    ; ---- E: the consumables
    (liquid water) (cold water) (no_color water) (no_aroma water)
    (no_taste water) (light water) (wet water) (soft water) (clean water)
    (whole water)
    (liquid milk) (warm milk) (white milk) (no_aroma milk) (sweet milk)
    (light milk) (wet milk) (soft milk) (clean milk) (whole milk)
    (liquid cola) (warm cola) (brown cola) (no_aroma cola) (sweet cola)
    (dark cola) (wet cola) (soft cola) (clean cola) (whole cola)
    (solid white_bread) (warm white_bread) (white white_bread)
    (no_aroma white_bread) (no_taste white_bread) (light white_bread)
    (dry white_bread) (soft white_bread) (clean white_bread)
    (whole white_bread)
    (solid ice_cubes) (cold ice_cubes) (no_color ice_cubes) (no_aroma ice_cubes)
    (no_taste ice_cubes) (light ice_cubes) (wet ice_cubes) (hard ice_cubes)
    (clean ice_cubes) (whole ice_cubes)
    (solid pringles) (warm pringles) (white pringles) (no_aroma pringles)
    (salty pringles) (light pringles) (dry pringles) (hard pringles)
    (clean pringles) (whole pringles)
    (solid chamomile_tea_bag) (warm chamomile_tea_bag)
    (white chamomile_tea_bag) (chamomile chamomile_tea_bag)
    (bitter chamomile_tea_bag) (light chamomile_tea_bag)
    (dry chamomile_tea_bag) (soft chamomile_tea_bag)
    (clean chamomile_tea_bag) (whole chamomile_tea_bag)
    (solid mint_tea_bag) (warm mint_tea_bag) (white mint_tea_bag)
    (mint mint_tea_bag) (bitter mint_tea_bag) (dark mint_tea_bag)
    (dry mint_tea_bag) (soft mint_tea_bag) (clean mint_tea_bag)
    (whole mint_tea_bag)
    ; ---- E: containers, table, hand and devices (solid, hard, dry, clean)
    (solid water_pitcher) (warm water_pitcher) (no_color water_pitcher)
    (solid milk_pitcher) (warm milk_pitcher) (white milk_pitcher)
    (solid cola_bottle) (warm cola_bottle) (no_color cola_bottle)
    (solid plate) (warm plate) (white plate)
    (solid pringles_box) (warm pringles_box) (purple pringles_box)
    (solid glass) (warm glass) (no_color glass)
    (solid mug) (warm mug) (purple mug)
    (solid tray) (warm tray) (gray tray)
    (solid table) (warm table) (brown table)
    (solid robot_hand) (warm robot_hand) (gray robot_hand)
    (solid toaster) (warm toaster) (gray toaster)
    (solid microwave) (warm microwave) (gray microwave)
    (solid blender) (warm blender) (gray blender)
    (solid hair_dryer) (warm hair_dryer) (purple hair_dryer)
    (solid fridge) (cold fridge) (white fridge)
    (solid contact_grill) (warm contact_grill) (gray contact_grill)
    (solid ice_bucket) (warm ice_bucket) (no_color ice_bucket)
    (solid kettle) (warm kettle) (white kettle)
    (hard ice_bucket) (hard kettle) (dry ice_bucket) (dry kettle)
    (clean ice_bucket) (clean kettle) (whole ice_bucket) (whole kettle)
    (hard water_pitcher) (hard milk_pitcher) (hard cola_bottle) (hard plate)
    (hard pringles_box) (hard glass) (hard mug) (hard tray) (hard table)
    (hard robot_hand) (hard toaster) (hard microwave) (hard blender)
    (hard hair_dryer) (hard fridge) (hard contact_grill)
    (dry water_pitcher) (dry milk_pitcher) (dry cola_bottle) (dry plate)
    (dry pringles_box) (dry glass) (dry mug) (dry tray) (dry table)
    (dry robot_hand) (dry toaster) (dry microwave) (dry blender)
    (dry hair_dryer) (dry fridge) (dry contact_grill)
    (clean water_pitcher) (clean milk_pitcher) (clean cola_bottle)
    (clean plate) (clean pringles_box) (clean glass) (clean mug) (clean tray)
    (clean table) (clean robot_hand) (clean toaster) (clean microwave)
    (clean blender) (clean hair_dryer) (clean fridge) (clean contact_grill)
    (whole water_pitcher) (whole milk_pitcher) (whole cola_bottle)
    (whole plate) (whole pringles_box) (whole glass) (whole mug) (whole tray)
    (whole table) (whole robot_hand) (whole toaster) (whole microwave)
    (whole blender) (whole hair_dryer) (whole fridge) (whole contact_grill)

    ; ---- S: content
    (inside water water_pitcher) (inside water_pitcher table)
    (inside milk milk_pitcher) (inside milk_pitcher table)
    (inside cola cola_bottle) (inside cola_bottle table)
    (inside pringles pringles_box) (inside pringles_box table)
    (inside white_bread table) (inside chamomile_tea_bag table)
    (inside mint_tea_bag table) (inside plate table) (inside tray table)
    (inside ice_cubes ice_bucket) (inside ice_bucket table) (inside kettle table)
    (inside glass table) (inside mug table) (inside hair_dryer table)
    ; ---- S: the hair dryer is distant from everything else
    (distant hair_dryer robot_hand) (distant hair_dryer table)
    (distant hair_dryer water) (distant hair_dryer milk) (distant hair_dryer cola)
    (distant hair_dryer white_bread) (distant hair_dryer pringles)
    (distant hair_dryer chamomile_tea_bag) (distant hair_dryer mint_tea_bag)
    (distant hair_dryer water_pitcher) (distant hair_dryer milk_pitcher)
    (distant hair_dryer cola_bottle) (distant hair_dryer plate)
    (distant hair_dryer pringles_box) (distant hair_dryer glass)
    (distant hair_dryer mug) (distant hair_dryer tray) (distant hair_dryer toaster)
    (distant hair_dryer microwave) (distant hair_dryer blender)
    (distant hair_dryer fridge) (distant hair_dryer contact_grill)
    (distant hair_dryer ice_cubes) (distant hair_dryer ice_bucket)
    (distant hair_dryer kettle)
    ; ---- S: permeability (liquids stay only in impermeable places)
    (impermeable water_pitcher) (impermeable milk_pitcher)
    (impermeable cola_bottle) (impermeable glass) (impermeable mug)
    (impermeable pringles_box) (impermeable blender)
    (impermeable ice_bucket) (impermeable kettle)
    (permeable plate) (permeable tray) (permeable table) (permeable robot_hand)
    (permeable toaster) (permeable microwave) (permeable fridge)
    (permeable contact_grill) (permeable chamomile_tea_bag)
    (permeable mint_tea_bag)

    ; ---- D: places without a door are open; devices with one are closed
    (open table) (open water_pitcher) (open milk_pitcher) (open cola_bottle)
    (open plate) (open pringles_box) (open glass) (open mug) (open tray)
    (open toaster) (open blender) (open ice_bucket) (open kettle)
    (closed microwave) (closed fridge) (closed contact_grill)
    ; ---- D: all devices are off
    (off toaster) (off microwave) (off blender) (off hair_dryer) (off fridge)
    (off contact_grill) (off kettle))
  ; placeholder (goal 4); catalog entries replace it
  (:goal (and (hot white_bread) (hard white_bread) (brown white_bread)
              (inside white_bread plate) (inside plate tray))))
