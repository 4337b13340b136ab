; A robot serves cups and plates with a tray: what stands on the tray moves with it
; (a conditional effect over every item), switches toggle (conditional effects), and
; "served" is a derived predicate. Written for vbp-asp's ADL support; the views in
; views.yaml keep the elementary attributes first, then the spatial relations, then
; the devices, as the paper's kitchen does.
(define (domain tray)
  (:requirements :adl :derived-predicates :typing)
  (:types item place - object
          cup plate - item)
  (:constants sink stove table - place)
  (:predicates
    ; elementary attributes
    (clean ?i - item) (filled ?c - cup) (hot ?c - cup)
    (served ?i - item)                    ; derived: clean, at the table, a cup filled
    ; spatial relations
    (at ?i - item ?p - place) (on-tray ?i - item) (tray-at ?p - place)
    (robot-at ?p - place) (carrying)
    ; devices
    (tap-on) (kettle-on))

  (:derived (served ?i - item)
    (and (clean ?i) (at ?i table)
         (forall (?c - cup) (imply (= ?c ?i) (filled ?c)))))

  (:action move
    :parameters (?from ?to - place)
    :precondition (and (robot-at ?from) (not (= ?from ?to)))
    :effect (and (not (robot-at ?from)) (robot-at ?to)
                 (when (carrying) (and (not (tray-at ?from)) (tray-at ?to)))
                 (forall (?i - item)
                   (when (and (carrying) (on-tray ?i))
                         (and (not (at ?i ?from)) (at ?i ?to))))))

  (:action lift-tray
    :parameters (?p - place)
    :precondition (and (robot-at ?p) (tray-at ?p) (not (carrying)))
    :effect (carrying))

  (:action lower-tray
    :parameters ()
    :precondition (carrying)
    :effect (not (carrying)))

  (:action load
    :parameters (?i - item ?p - place)
    :precondition (and (robot-at ?p) (tray-at ?p) (at ?i ?p) (not (on-tray ?i))
                       (not (carrying)))
    :effect (on-tray ?i))

  (:action unload
    :parameters (?i - item ?p - place)
    :precondition (and (robot-at ?p) (tray-at ?p) (on-tray ?i) (at ?i ?p) (not (carrying)))
    :effect (not (on-tray ?i)))

  (:action wash
    :parameters (?i - item)
    :precondition (and (robot-at sink) (at ?i sink) (tap-on) (not (on-tray ?i)))
    :effect (and (clean ?i)
                 (forall (?c - cup) (when (= ?c ?i) (not (filled ?c))))))

  (:action fill
    :parameters (?c - cup)
    :precondition (and (robot-at sink) (at ?c sink) (tap-on) (clean ?c) (not (on-tray ?c)))
    :effect (filled ?c))

  (:action heat
    :parameters (?c - cup)
    :precondition (and (robot-at stove) (at ?c stove) (filled ?c) (kettle-on)
                       (not (on-tray ?c)))
    :effect (hot ?c))

  (:action switch-tap
    :parameters ()
    :precondition (robot-at sink)
    :effect (and (when (tap-on) (not (tap-on))) (when (not (tap-on)) (tap-on))))

  (:action switch-kettle
    :parameters ()
    :precondition (robot-at stove)
    :effect (and (when (kettle-on) (not (kettle-on))) (when (not (kettle-on)) (kettle-on)))))
