(define (problem bw-10-2) (:domain BLOCKS) (:objects b0 b1 b2 b3 b4 b5 b6 b7 b8 b9 - block)
(:INIT (HANDEMPTY) (ONTABLE b5) (ON b9 b5) (ON b3 b9) (CLEAR b3) (ONTABLE b4) (ON b6 b4) (ON b7 b6) (ON b2 b7) (ON b8 b2) (ON b1 b8) (ON b0 b1) (CLEAR b0))
(:goal (AND (ON b7 b9) (ON b6 b5) (ON b2 b3) (ON b8 b2) (ON b0 b8))))
