-- The mean argument of perigee (the averaged eccentricity vector's direction): where on the orbit
-- the perigee's extra drag falls. Records stored before it have none.
ALTER TABLE tracking_records ADD COLUMN mean_argp_rad REAL;
