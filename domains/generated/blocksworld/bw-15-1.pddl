(define (problem bw-15-1) (:domain BLOCKS) (:objects b0 b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12 b13 b14 - block)
(:INIT (HANDEMPTY) (ONTABLE b14) (CLEAR b14) (ONTABLE b10) (ON b0 b10) (ON b13 b0) (ON b6 b13) (CLEAR b6) (ONTABLE b5) (ON b3 b5) (ON b8 b3) (CLEAR b8) (ONTABLE b7) (ON b11 b7) (ON b4 b11) (CLEAR b4) (ONTABLE b1) (CLEAR b1) (ONTABLE b12) (ON b9 b12) (ON b2 b9) (CLEAR b2))
(:goal (AND (ON b12 b9) (ON b13 b12) (ON b5 b13) (ON b2 b5) (ON b1 b2) (ON b4 b1) (ON b7 b10) (ON b14 b7) (ON b0 b8) (ON b11 b0) (ON b6 b11) (ON b3 b6))))
