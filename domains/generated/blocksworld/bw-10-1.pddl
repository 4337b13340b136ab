(define (problem bw-10-1) (:domain BLOCKS) (:objects b0 b1 b2 b3 b4 b5 b6 b7 b8 b9 - block)
(:INIT (HANDEMPTY) (ONTABLE b6) (ON b8 b6) (CLEAR b8) (ONTABLE b9) (CLEAR b9) (ONTABLE b7) (ON b5 b7) (ON b3 b5) (ON b0 b3) (CLEAR b0) (ONTABLE b4) (ON b1 b4) (ON b2 b1) (CLEAR b2))
(:goal (AND (ON b3 b2) (ON b9 b3) (ON b8 b9) (ON b4 b8) (ON b6 b4) (ON b7 b6) (ON b0 b7) (ON b5 b0) (ON b1 b5))))
