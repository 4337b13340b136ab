; VARIANT no_door_skill of domains/kitchen/domain.pddl: the kitchen of variant
; kettle_ice (an electric kettle and ice cubes beside microwave and fridge; see
; ../kettle_ice/domain.pddl) operated by a robot that has no skill to open a
; door or lid -- the paper's Sec. VI: "in a later view the robot might miss the
; skill to open it".  The only change against ../kettle_ice/domain.pddl: the
; action open is gone (close stays).  Microwave, fridge and contact grill stand
; closed in the scene, so nothing can be put into them or taken out.  View 1
; (R u E) and view 2 (R u E u S) cannot see this: open has only D effects and
; (open ?c) is a D precondition of put_in and get_out.  A plan that heats in
; the microwave, cools in the fridge or grills has no refinement in view 3;
; kettle, hair dryer, ice cubes and toaster work.
; Predicates and types are those of kettle_ice; views/kitchen.yaml applies.
;
; Kitchen domain of Hasler, Tanneberg, Gienger: "Efficient symbolic planning with
; views" (Sec. IV, Tables I-III), reconstructed: the paper's domain file is not
; published.  A robot (its hand is the object robot_hand) works at a kitchen
; table with six household devices.  What a device does is modelled with
; ELEMENTARY ATTRIBUTES (hot, hard, brown, ...) instead of compound ones like
; "toasted", so that one goal can be reached with different devices (hot milk:
; microwave or hair dryer).
;
; Predicate groups (Table I; views/kitchen.yaml lists the same groups):
;   R required   : present absent                        (presence)
;   E elementary : hot warm cold                         (temperature)
;                  solid liquid gas                      (state of matter)
;                  white brown gray purple no_color      (color)
;                  chamomile mint no_aroma               (aroma)
;                  salty bitter sweet sour no_taste      (taste)
;                  light dark                            (brightness)
;                  dry wet  soft hard  clean dirty  whole granular
;   S spatial    : inside outside                        (content, binary)
;                  close distant                         (distance, binary)
;                  permeable impermeable                 (permeability)
;   D device     : closed open  off on                   (openness, activity)
; One predicate per value.  Elementary predicates are unary (?o); (inside ?x ?y)
; reads "?x is inside ?y" everywhere (the hand, the table, a container or a
; device is the ?y); (close ?d ?x) reads "device ?d is close to ?x".
;
; Modelling choices:
; - Exclusive values stay exclusive: an action that sets a value of an exclusive
;   attribute deletes all the other values (use_microwave deletes cold and warm,
;   exactly as Table III a).  Aroma and taste are not exclusive but mix: a
;   transfer only deletes no_aroma / no_taste (Table III b).  So cola can never
;   be hot and cold at once: combined goal 0+1 is unsolvable.
; - Temperature: cold = chilled, warm = room temperature, hot = heated.
;   Temperatures change only through devices.  The microwave heats wet things
;   only (it heats water); the hair dryer gives little heat: it brings a warm
;   (room temperature) thing to hot, not a cold one; the fridge cools anything.
;   Toaster and contact grill heat solids and make them brown and dark; only
;   the toaster dries them out to hard (the grill presses them and leaves them
;   soft inside).  The blender crumbles whole solids to granular.
; - Devices work only when on.  The ones with a door or lid (microwave, fridge,
;   contact grill: type a_lidded_device, the only things open/close apply to)
;   work only when closed.  The toaster's slots and the blender jar are open
;   (their lids are not modelled); the hair dryer has no cavity.  Microwave and
;   fridge act on what is inside a container standing inside them (Table III
;   a); toaster, grill and blender on what is directly inside them; the hair
;   dryer on what is inside a container it has been brought close to
;   (approach_with, while held).  A use action changes one object: other
;   things in the same container keep their values (no quantifiers).
; - Every device keeps a typed parameter with (present ?device) in its use
;   action, so FILTER never drops the device (the role of group R).  All
;   attribute changes (E effects) are made by device and transfer actions;
;   manipulation actions have S or D effects only, so FILTER removes them whole
;   from view 1 and MODIFY offers them again in the view that needs them.
; - Manipulation: a thing is held when it is inside robot_hand.  get_out takes
;   a solid out of an open place into the hand, put_in (Table III c, exactly)
;   puts a held solid into an open place.  Places without a door (table,
;   containers, toaster, blender) are open in the scene and stay so.  The hand
;   has no capacity limit (Table III c does not free the hand).  Liquids move
;   only by pour, from a held container into an open impermeable container
;   standing in an open place, so they are always in impermeable containers;
;   liquids may mix (goals 0+3 and 1+3 put cola and water into one glass).
;   Large devices stand in the kitchen (inside nothing) and cannot be moved;
;   the hair dryer lies on the table.  Every movable thing is inside exactly
;   one place at any time.
; - Transfers move an attribute between two things inside the same container:
;   mint and chamomile (from a tea bag into a hot liquid, Table III b) and salt
;   (from a salty granular thing, crumbled pringles, onto a food: goal 5's
;   salty bread).
; - absent, outside, gas, sour and dirty complete Table I's attributes but no
;   action or scene fact needs them (Table III c tracks content by inside
;   alone; nothing here evaporates, sours or soils).
; - Names: open and close are both actions and predicates, as in the paper.
; Unit cost (no :action-costs, no metric).

(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :equality)

  (:types
    a_thing
    a_hand a_food a_tea_bag a_place - a_thing
    a_table a_container a_device - a_place
    a_toaster a_blender a_hair_dryer a_kettle a_lidded_device - a_device
    a_microwave a_fridge a_contact_grill - a_lidded_device)

  (:predicates
    ; R required: presence
    (absent ?o - a_thing) (present ?o - a_thing)
    ; E elementary
    (hot ?o - a_thing) (warm ?o - a_thing) (cold ?o - a_thing)
    (solid ?o - a_thing) (liquid ?o - a_thing) (gas ?o - a_thing)
    (white ?o - a_thing) (brown ?o - a_thing) (gray ?o - a_thing)
    (purple ?o - a_thing) (no_color ?o - a_thing)
    (chamomile ?o - a_thing) (mint ?o - a_thing) (no_aroma ?o - a_thing)
    (salty ?o - a_thing) (bitter ?o - a_thing) (sweet ?o - a_thing)
    (sour ?o - a_thing) (no_taste ?o - a_thing)
    (light ?o - a_thing) (dark ?o - a_thing)
    (dry ?o - a_thing) (wet ?o - a_thing)
    (soft ?o - a_thing) (hard ?o - a_thing)
    (clean ?o - a_thing) (dirty ?o - a_thing)
    (whole ?o - a_thing) (granular ?o - a_thing)
    ; S spatial
    (inside ?o - a_thing ?p - a_thing) (outside ?o - a_thing ?p - a_thing)
    (close ?o - a_thing ?p - a_thing) (distant ?o - a_thing ?p - a_thing)
    (permeable ?o - a_thing) (impermeable ?o - a_thing)
    ; D device
    (closed ?o - a_thing) (open ?o - a_thing)
    (off ?o - a_thing) (on ?o - a_thing))

  ; ---------------------------------------------------------------- devices

  ; Table III a): heat a wet object ?o inside a container ?c inside the microwave.
  (:action use_microwave
    :parameters (?m - a_microwave ?o - a_thing ?c - a_container)
    :precondition (and (present ?m) (wet ?o) (inside ?c ?m) (inside ?o ?c)
                       (closed ?m) (on ?m))
    :effect (and (hot ?o) (not (cold ?o)) (not (warm ?o))))

  ; Cool anything inside a container inside the fridge.
  (:action use_fridge
    :parameters (?f - a_fridge ?o - a_thing ?c - a_container)
    :precondition (and (present ?f) (inside ?c ?f) (inside ?o ?c)
                       (closed ?f) (on ?f))
    :effect (and (cold ?o) (not (hot ?o)) (not (warm ?o))))

  ; Blow hot air at a container the dryer is close to: a warm content gets hot.
  (:action use_hair_dryer
    :parameters (?d - a_hair_dryer ?o - a_thing ?c - a_container)
    :precondition (and (present ?d) (warm ?o) (close ?d ?c) (inside ?o ?c)
                       (on ?d))
    :effect (and (hot ?o) (not (cold ?o)) (not (warm ?o))))

  ; Toast a whole solid in the slots: hot, dry, hard, brown, dark.
  (:action use_toaster
    :parameters (?t - a_toaster ?o - a_thing)
    :precondition (and (present ?t) (solid ?o) (whole ?o) (inside ?o ?t) (on ?t))
    :effect (and (hot ?o) (not (cold ?o)) (not (warm ?o))
                 (dry ?o) (not (wet ?o)) (hard ?o) (not (soft ?o))
                 (brown ?o) (not (white ?o)) (not (gray ?o))
                 (not (purple ?o)) (not (no_color ?o))
                 (dark ?o) (not (light ?o))))

  ; Grill a solid between the hot plates: hot, brown, dark (soft inside).
  (:action use_contact_grill
    :parameters (?g - a_contact_grill ?o - a_thing)
    :precondition (and (present ?g) (solid ?o) (inside ?o ?g) (closed ?g) (on ?g))
    :effect (and (hot ?o) (not (cold ?o)) (not (warm ?o))
                 (brown ?o) (not (white ?o)) (not (gray ?o))
                 (not (purple ?o)) (not (no_color ?o))
                 (dark ?o) (not (light ?o))))

  ; Crumble a whole solid to granular.
  (:action use_blender
    :parameters (?b - a_blender ?o - a_thing)
    :precondition (and (present ?b) (solid ?o) (whole ?o) (inside ?o ?b) (on ?b))
    :effect (and (granular ?o) (not (whole ?o))))

  ; VARIANT: heat the liquid ?o poured into the kettle ?k.
  (:action use_kettle
    :parameters (?k - a_kettle ?o - a_thing)
    :precondition (and (present ?k) (liquid ?o) (inside ?o ?k) (on ?k))
    :effect (and (hot ?o) (not (cold ?o)) (not (warm ?o))))

  ; -------------------------------------------------------------- transfers

  ; Table III b): mint aroma from ?o1 into a hot liquid ?o2, both inside ?c.
  (:action transfer_mint
    :parameters (?o1 - a_thing ?o2 - a_food ?c - a_container)
    :precondition (and (mint ?o1) (hot ?o2) (liquid ?o2)
                       (inside ?o1 ?c) (inside ?o2 ?c))
    :effect (and (mint ?o2) (not (no_aroma ?o2))))

  ; The chamomile analogue of Table III b).
  (:action transfer_chamomile
    :parameters (?o1 - a_thing ?o2 - a_food ?c - a_container)
    :precondition (and (chamomile ?o1) (hot ?o2) (liquid ?o2)
                       (inside ?o1 ?c) (inside ?o2 ?c))
    :effect (and (chamomile ?o2) (not (no_aroma ?o2))))

  ; Sprinkle a salty granular ?o1 (crumbled pringles) onto ?o2, both inside ?c.
  (:action transfer_salt
    :parameters (?o1 - a_thing ?o2 - a_food ?c - a_container)
    :precondition (and (salty ?o1) (granular ?o1) (not (= ?o1 ?o2))
                       (inside ?o1 ?c) (inside ?o2 ?c))
    :effect (and (salty ?o2) (not (no_taste ?o2))))

  ; VARIANT: a cold solid ?o1 (ice cubes) chills the liquid ?o2, both inside ?c.
  ; Any cold solid does (the fridge itself is cold): only the spatial view
  ; says that the fridge never stands inside a container.
  (:action transfer_cold
    :parameters (?o1 - a_thing ?o2 - a_food ?c - a_container)
    :precondition (and (cold ?o1) (solid ?o1) (liquid ?o2) (not (= ?o1 ?o2))
                       (inside ?o1 ?c) (inside ?o2 ?c))
    :effect (and (cold ?o2) (not (hot ?o2)) (not (warm ?o2))))

  ; ----------------------------------------------------------- manipulation

  ; Table III c): put a held solid ?o into an open place ?c.
  (:action put_in
    :parameters (?o - a_thing ?c - a_place ?h - a_hand)
    :precondition (and (solid ?o) (inside ?o ?h) (open ?c))
    :effect (and (inside ?o ?c) (not (inside ?o ?h))))

  ; Take a solid ?o out of an open place ?c into the hand.
  (:action get_out
    :parameters (?o - a_thing ?c - a_place ?h - a_hand)
    :precondition (and (solid ?o) (inside ?o ?c) (open ?c))
    :effect (and (inside ?o ?h) (not (inside ?o ?c))))

  ; Bring a held device ?d close to ?o.
  (:action approach_with
    :parameters (?d - a_device ?o - a_thing ?h - a_hand)
    :precondition (and (inside ?d ?h) (distant ?d ?o))
    :effect (and (close ?d ?o) (not (distant ?d ?o))))

  ; Pour liquid ?l from a held container ?from into an open impermeable ?to
  ; that stands in an open place ?p (not in a closed device, not in the hand).
  ; VARIANT: ?from is any place (the held kettle too), not only a container.
  (:action pour
    :parameters (?l - a_food ?from - a_place ?to - a_place ?p - a_place
                 ?h - a_hand)
    :precondition (and (liquid ?l) (inside ?l ?from) (inside ?from ?h)
                       (open ?to) (impermeable ?to) (inside ?to ?p) (open ?p))
    :effect (and (inside ?l ?to) (not (inside ?l ?from))))

  ; VARIANT no_door_skill: no open action.

  (:action close
    :parameters (?d - a_lidded_device)
    :precondition (open ?d)
    :effect (and (closed ?d) (not (open ?d))))

  (:action switch_on
    :parameters (?d - a_device)
    :precondition (off ?d)
    :effect (and (on ?d) (not (off ?d))))

  (:action switch_off
    :parameters (?d - a_device)
    :precondition (on ?d)
    :effect (and (off ?d) (not (on ?d)))))
