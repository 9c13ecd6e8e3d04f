-- The fitted mean a at each drag estimate's epoch (its last measurement) and its 1-σ: the fit's
-- curve through the window's tracking, which plans start from instead of the last record alone
-- (one record's mean a carries the tracking's whole noise), and the tracking record of that last
-- measurement, which a plan must be starting from. Estimates stored before have none.
ALTER TABLE drag_estimates ADD COLUMN fitted_a_m REAL;
ALTER TABLE drag_estimates ADD COLUMN fitted_a_sigma_m REAL;
ALTER TABLE drag_estimates ADD COLUMN fitted_record_id INTEGER;
