(define (problem bw-15-2) (:domain BLOCKS) (:objects b0 b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12 b13 b14 - block)
(:INIT (HANDEMPTY) (ONTABLE b9) (ON b3 b9) (ON b6 b3) (ON b12 b6) (ON b10 b12) (ON b7 b10) (ON b8 b7) (ON b4 b8) (ON b2 b4) (ON b5 b2) (ON b11 b5) (ON b1 b11) (ON b0 b1) (ON b14 b0) (ON b13 b14) (CLEAR b13))
(:goal (AND (ON b9 b7) (ON b10 b9) (ON b13 b10) (ON b4 b13) (ON b6 b4) (ON b1 b6) (ON b5 b1) (ON b12 b5) (ON b0 b12) (ON b11 b0) (ON b3 b11) (ON b14 b3) (ON b8 b14) (ON b2 b8))))
