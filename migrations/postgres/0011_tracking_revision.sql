-- A satellite's tracking revision: raised in the same transaction as every change to its tracking
-- records (new records, quarantine, release). A reader that saw revision r and the records after
-- it may keep what it rendered of them until the revision moves (the states list's cache).
ALTER TABLE satellites ADD COLUMN tracking_revision BIGINT NOT NULL DEFAULT 0;
